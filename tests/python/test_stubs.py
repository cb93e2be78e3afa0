"""The hand-kept stubs (python/swarmbox/_swarmbox.pyi) against the built module: every class,
function, method, property and attribute of swarmbox._swarmbox is in the stub and nothing else is,
each function with the parameters pybind11's signature gives (names, kinds, which have defaults),
and each exception with the attributes a raised one carries. A binding added without its stub, or
an argument renamed, fails here; so does a stub the build did not copy."""
import ast
import inspect
import pathlib
import re

import numpy as np
import pytest

import swarmbox as sb
from conftest import SOURCE, world_path
from swarmbox import _signatures

STUB = SOURCE / "python" / "swarmbox" / "_swarmbox.pyi"
KINDS = {inspect.Parameter.POSITIONAL_ONLY: "positional-only", inspect.Parameter.POSITIONAL_OR_KEYWORD: "positional",
         inspect.Parameter.VAR_POSITIONAL: "*args", inspect.Parameter.KEYWORD_ONLY: "keyword-only",
         inspect.Parameter.VAR_KEYWORD: "**kwargs"}


def output_options():
    """The output options the module's **kwargs take, as its own error lists them."""
    with pytest.raises(TypeError, match="unknown output option") as e:
        sb.Simulation(sb.load_world(world_path("consensus_graph_path.yaml")), outputs={"no such option": 1})
    return re.search(r"\(([^)]*)\)$", str(e.value)).group(1).split(", ")


def raised(exception):
    """An instance of each of the module's exceptions, raised by the module itself."""
    if exception is sb.WorldError:
        with pytest.raises(sb.WorldError) as e:
            sb.world_from_yaml("robots: [")
        return e.value
    if exception is sb.NumericalBlowUp:
        sim = sb.Simulation(sb.load_world(world_path("consensus_graph_path.yaml")))
        with pytest.raises(sb.NumericalBlowUp) as e:
            sim.step(np.full((sim.n, 2), np.nan))
        return e.value
    raise AssertionError(f"no way to raise {exception.__name__} here: add one to raised()")


# ---- the two surfaces, as {qualified name: what it is} --------------------------------------------

def parameters(args):
    """An ast.arguments as [(name, kind, has a default)]."""
    positional = args.posonlyargs + args.args
    with_default = len(positional) - len(args.defaults)
    out = [(a.arg, "positional-only" if i < len(args.posonlyargs) else "positional", i >= with_default)
           for i, a in enumerate(positional)]
    if args.vararg:
        out.append((args.vararg.arg, "*args", False))
    out += [(a.arg, "keyword-only", d is not None) for a, d in zip(args.kwonlyargs, args.kw_defaults)]
    if args.kwarg:
        out.append((args.kwarg.arg, "**kwargs", False))
    return out


def stub_surface(text):
    """The stub's classes ("class", bases), functions ("function", [parameters of each overload]),
    properties and attributes; stub-only type aliases (plain assignments) must be private."""
    surface, problems = {}, []

    def add(body, prefix):
        for node in body:
            name = prefix + getattr(node, "name", "")
            if isinstance(node, ast.ClassDef):
                surface[name] = ("class", sorted(ast.unparse(b) for b in node.bases))
                add(node.body, name + ".")
            elif isinstance(node, ast.FunctionDef):
                if any(ast.unparse(d) == "property" for d in node.decorator_list):
                    surface[name] = ("property",)
                else:  # overloads: one parameter list each
                    surface.setdefault(name, ("function", []))[1].append(parameters(node.args))
            elif isinstance(node, ast.AnnAssign):
                surface[prefix + node.target.id] = ("attribute", ast.unparse(node.annotation))
            elif isinstance(node, ast.Assign):
                problems.extend(f"{prefix}{t.id}: a type alias of the stub alone must be private (_{t.id})"
                                for t in node.targets if not t.id.startswith("_"))
    add(ast.parse(text).body, "")
    return surface, problems


def signature(function, options):
    """pybind11's signature of function as [(name, kind, has a default)]; its **kwargs are the
    output options, which the stub names one by one (keyword-only, with defaults)."""
    parsed = _signatures.parse(inspect.unwrap(function).__doc__)
    if parsed is None:
        return None
    out = []
    for p in parsed[0].parameters.values():
        if p.kind is inspect.Parameter.VAR_KEYWORD:
            out += [(option, "keyword-only", True) for option in options]
        else:
            out.append((p.name, KINDS[p.kind], p.default is not inspect.Parameter.empty))
    return out


def module_surface(module):
    """What the built module has, in stub_surface's terms: the extension's own members (dunders
    but __version__ and __init__ left out, and what the package adds to its classes: _repr_html_)."""
    options, surface = output_options(), {}
    for name, value in vars(module).items():
        if name.startswith("__") and name != "__version__":
            continue
        if isinstance(value, type):
            surface[name] = ("class", sorted(b.__name__ for b in value.__bases__
                                             if b.__name__ not in ("object", "pybind11_object")))
            for member, attribute in vars(value).items():
                if member.startswith("_") and member != "__init__" or type(attribute).__name__ == "wrapper_descriptor":
                    continue  # private, or the __init__ slot of a class without py::init: no constructor
                kind = ("property",) if isinstance(attribute, property) else ("function", signature(attribute, options))
                surface[f"{name}.{member}"] = kind
            if issubclass(value, BaseException):
                for attribute, held in vars(raised(value)).items():
                    surface[f"{name}.{attribute}"] = ("attribute", type(held).__name__)
        elif callable(value):
            surface[name] = ("function", signature(value, options))
        else:
            surface[name] = ("attribute", type(value).__name__)
    return surface


def in_order(params):
    """Parameters as calls see them: positional ones in order, keyword-only ones in any."""
    params = list(params)
    return [p for p in params if p[1] != "keyword-only"], sorted(p for p in params if p[1] == "keyword-only")


def differences(stub, module):
    """Every way the stub's surface differs from the module's, one line each."""
    out = []
    for name in sorted(set(stub) | set(module)):
        if name not in stub:
            out.append(f"{name}: in the module, not in the stub")
        elif name not in module:
            out.append(f"{name}: in the stub, not in the module")
        elif stub[name][0] != module[name][0]:
            out.append(f"{name}: a {module[name][0]} in the module, a {stub[name][0]} in the stub")
        elif stub[name][0] == "function":
            real, overloads = module[name][1], stub[name][1]
            if real is None:
                out.append(f"{name}: its docstring does not begin with a signature Python can read")
                continue
            for stubbed in overloads:
                # an overload may drop a default (distances: Literal[True]); names and kinds it keeps
                keep = (lambda p: p[:2]) if len(overloads) > 1 else (lambda p: p)
                if in_order(map(keep, stubbed)) != in_order(map(keep, real)):
                    out.append(f"{name}: the stub's parameters {stubbed} are not the module's {real}")
        elif stub[name][0] == "attribute" and stub[name][1] not in (module[name][1], f"Optional[{module[name][1]}]"):
            out.append(f"{name}: a {module[name][1]} in the module, {stub[name][1]} in the stub")
        elif stub[name][0] == "class" and stub[name] != module[name]:
            out.append(f"{name}: derives from {module[name][1]} in the module, {stub[name][1]} in the stub")
    return out


# ---- the checks ----------------------------------------------------------------------------------

def test_the_stubs_name_what_the_module_has_with_its_parameters():
    stub, problems = stub_surface(STUB.read_text())
    found = problems + differences(stub, module_surface(sb._swarmbox))
    assert not found, "python/swarmbox/_swarmbox.pyi differs from the built module:\n" + "\n".join(found)


@pytest.mark.parametrize("edit,found", [
    (("def number(self, key: str, default", "def number(self, key: str, fallback"), "ControllerParams.number"),
    (("def registered_metrics() -> List[str]: ...\n", ""), "registered_metrics: in the module, not in the stub"),
    (("    def done(self) -> bool: ...\n", "    def done(self) -> bool: ...\n    def rewind(self) -> None: ...\n"),
     "Simulation.rewind: in the stub, not in the module"),
    (("fps: float = ..., speed", "speed"), "Simulation.run"),  # an output option left out
    (("    file: str\n", ""), "WorldError.file: in the module, not in the stub"),
    (("_Row = Dict", "Row = Dict"), "Row: a type alias of the stub alone must be private"),
])
def test_a_stub_that_differs_from_the_module_is_caught(edit, found):
    # the check itself, on the stub edited as someone might forget to: each edit is reported
    text = STUB.read_text()
    assert edit[0] in text
    stub, problems = stub_surface(text.replace(edit[0], edit[1], 1))
    found_lines = problems + differences(stub, module_surface(sb._swarmbox))
    assert any(found in line for line in found_lines), found_lines


def test_output_options_are_typed_for_outputs_as_for_run():
    assert set(sb._types.OutputOptions.__annotations__) == set(output_options())


def test_the_package_ships_the_hand_kept_stubs():
    # the build copies them (python/CMakeLists.txt): a stale or generated copy would be what mypy reads
    package = pathlib.Path(sb.__file__).parent
    assert (package / "py.typed").exists()
    for name in ("_swarmbox.pyi", "_types.py"):
        assert (package / name).read_text() == (SOURCE / "python" / "swarmbox" / name).read_text(), \
            f"{package / name} is not python/swarmbox/{name}: rebuild (target swarmbox_python_files)"
