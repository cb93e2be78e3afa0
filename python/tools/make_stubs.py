"""Writes swarmbox/_swarmbox.pyi for the built extension: Debian's stubgen (python3-mypy) reads the
module's pybind11 signatures; the few things it writes that mypy would reject are mended here.

    /usr/bin/python3 python/tools/make_stubs.py build/python
"""
import builtins
import os
import pathlib
import re
import subprocess
import sys
import tempfile

# mypy.stubgen is compiled (mypyc): `python -m mypy.stubgen` cannot run it, its main() can
STUBGEN = "import sys; from mypy.stubgen import main; sys.argv[0] = 'stubgen'; main()"


def ndarray(match):
    # pybind11 writes numpy.ndarray[numpy.float64[m, 2]]; numpy's own generic is NDArray[dtype]
    return f"numpy.typing.NDArray[{match.group(1)}]"


def mend(text, known):
    text = re.sub(r"numpy\.ndarray\[(numpy\.\w+)(?:\[[^\]]*\])?\]", ndarray, text)
    # py::object results are dicts, lists or numbers as the docstring says: Any, not object
    text = re.sub(r"\) -> object:", ") -> Any:", text)

    # a property's docstring that begins "K: ..." reads to stubgen as a type: names it cannot know
    def unknown(m):
        return m.group(0) if m.group(1) in known else ") -> Any:"
    text = re.sub(r"\) -> ([A-Za-z_]\w*):", unknown, text)
    # a std::filesystem::path argument takes a str as well
    text = re.sub(r"\bos\.PathLike\b(?!\[)", "Union[str, os.PathLike[str]]", text)
    if "__version__" not in text:  # a module attribute stubgen leaves out
        text += "\n__version__: str\n"
    if "numpy.typing" in text:
        text = text.replace("import numpy\n", "import numpy\nimport numpy.typing\n", 1)
    for name in ("Any", "Union"):
        if re.search(rf"\b{name}\[|\b{name}\b", text) and not re.search(rf"^from typing import .*\b{name}\b", text, re.M):
            text = f"from typing import {name}\n" + text
    return text


def main():
    python_dir = pathlib.Path(sys.argv[1]).resolve()
    with tempfile.TemporaryDirectory() as tmp:
        # the extension alone in an empty package: the real __init__.py wraps its functions in
        # Python ones (signatures, notebooks), which stubgen would describe instead
        package = pathlib.Path(tmp) / "path" / "swarmbox"
        package.mkdir(parents=True)
        (package / "__init__.py").write_text("")
        for so in (python_dir / "swarmbox").glob("_swarmbox*.so"):
            (package / so.name).symlink_to(so)
        for lib in (python_dir / "swarmbox" / "lib").glob("libswarmbox.so.*"):  # a wheel's layout
            import ctypes
            ctypes.CDLL(str(lib))
        env = dict(os.environ, PYTHONPATH=str(package.parent))
        out = pathlib.Path(tmp) / "out"
        subprocess.run([sys.executable, "-c", STUBGEN, "-p", "swarmbox._swarmbox", "-o", str(out), "--quiet"],
                       check=True, env=env, cwd=tmp)  # not where a real swarmbox/ could shadow it
        text = (out / "swarmbox" / "_swarmbox.pyi").read_text()
    classes = set(re.findall(r"^class (\w+)", text, re.M))
    known = classes | set(dir(builtins)) | {"Any", "List", "Dict", "Optional", "Tuple", "Callable"}
    target = python_dir / "swarmbox" / "_swarmbox.pyi"
    target.write_text('"""Type stubs of the pybind11 module, written by python/tools/make_stubs.py."""\n'
                      + mend(text, known))


if __name__ == "__main__":
    main()
