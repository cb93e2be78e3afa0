"""inspect.signature() for the extension's functions. pybind11 writes each signature as the first
line of its docstring, which inspect does not read (it wants __text_signature__, which pybind11
does not give); so each public function becomes a thin Python function carrying __signature__
parsed from that line, with the rest of the docstring as its __doc__."""
import ast
import inspect
import re
from typing import Any, Callable, Dict, List, Optional, Tuple


class _Default:
    """A default that is not a literal (pybind11 prints its repr): shown as written."""

    def __init__(self, text: str) -> None:
        self.text = text

    def __repr__(self) -> str:
        return self.text


def _default(node: Optional[ast.expr]) -> Any:
    if node is None:
        return inspect.Parameter.empty
    try:
        return ast.literal_eval(node)
    except ValueError:
        return _Default(ast.unparse(node))


def _annotation(node: Optional[ast.expr]) -> Any:
    return inspect.Parameter.empty if node is None else ast.unparse(node).replace("swarmbox._swarmbox.", "")


def parse(doc: Optional[str], drop_self: bool = False) -> Optional[Tuple[inspect.Signature, str]]:
    """(signature, the docstring without its signature line), or None when the docstring does not
    begin with a signature that Python can read."""
    first, _, rest = (doc or "").partition("\n")
    m = re.fullmatch(r"\w+\((.*)\)(?: -> (.+))?", first.strip())
    if not m:
        return None
    try:
        tree = ast.parse(f"def f({m.group(1)}) -> {m.group(2) or 'None'}: pass")
    except SyntaxError:
        return None
    fn = tree.body[0]
    assert isinstance(fn, ast.FunctionDef)
    a = fn.args
    P = inspect.Parameter
    positional = a.posonlyargs + a.args
    defaults: List[Optional[ast.expr]] = [None] * (len(positional) - len(a.defaults)) + list(a.defaults)
    params = [P(x.arg, P.POSITIONAL_ONLY if i < len(a.posonlyargs) else P.POSITIONAL_OR_KEYWORD,
                default=_default(d), annotation=_annotation(x.annotation))
              for i, (x, d) in enumerate(zip(positional, defaults))]
    if drop_self and params and params[0].name == "self":
        params = params[1:]
    elif params and params[0].name == "self":
        params[0] = params[0].replace(annotation=P.empty)
    if a.vararg:
        params.append(P(a.vararg.arg, P.VAR_POSITIONAL))
    params += [P(x.arg, P.KEYWORD_ONLY, default=_default(d), annotation=_annotation(x.annotation))
               for x, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        params.append(P(a.kwarg.arg, P.VAR_KEYWORD))
    returns = _annotation(fn.returns) if m.group(2) else P.empty
    return inspect.Signature(params, return_annotation=returns), rest.strip()


def wrap(f: Callable[..., Any], owner: str = "") -> Callable[..., Any]:
    """f as a Python function with f's signature and docstring (f itself when it has none)."""
    parsed = parse(getattr(f, "__doc__", None))
    if parsed is None:
        return f

    def function(*args: Any, **kwargs: Any) -> Any:
        return f(*args, **kwargs)

    name = getattr(f, "__name__", "function")
    function.__name__ = name
    function.__qualname__ = f"{owner}.{name}" if owner else name
    function.__module__ = "swarmbox"
    function.__doc__ = parsed[1]
    function.__signature__ = parsed[0]  # type: ignore[attr-defined]
    function.__wrapped__ = f  # type: ignore[attr-defined]
    return function


def install(namespace: Dict[str, Any], classes: List[type], functions: List[str]) -> None:
    """Gives the classes' public methods, their constructors and the named module functions
    their signatures, in place."""
    for cls in classes:
        for name, value in list(vars(cls).items()):
            if not name.startswith("_") and type(value).__name__ == "instancemethod":
                setattr(cls, name, wrap(getattr(cls, name), cls.__name__))
        init = parse(getattr(vars(cls).get("__init__"), "__doc__", None), drop_self=True)
        if init is not None:
            setattr(cls, "__signature__", init[0].replace(return_annotation=inspect.Signature.empty))
    for name in functions:
        if type(namespace[name]).__name__ == "builtin_function_or_method":
            namespace[name] = wrap(namespace[name])
