"""Where the swarmbox program that belongs to this package is, and running it."""
import os
import pathlib
import sys
from typing import Dict, List, Optional, Sequence


def program() -> Optional[pathlib.Path]:
    """The swarmbox program beside this package: inside it (a wheel: swarmbox/bin/swarmbox), in the
    build tree (build/python/swarmbox -> build/swarmbox), or where `cmake --install` put it
    (P/lib/python3.X/dist-packages/swarmbox -> P/bin/swarmbox); None when there is none."""
    for folder in map(pathlib.Path, _package_folders()):
        candidates = [folder / "bin" / "swarmbox", folder.parent.parent / "swarmbox"]
        if folder.parent.name in ("dist-packages", "site-packages"):
            candidates.append(folder.parents[3] / "bin" / "swarmbox")
        for candidate in candidates:
            if candidate.is_file() and os.access(candidate, os.X_OK):
                return candidate
    return None


def _package_folders() -> List[str]:
    # the package's folders: one when installed, source and build tree for `pip install -e`
    import swarmbox
    return list(swarmbox.__path__)


def environment(path: pathlib.Path) -> Dict[str, str]:
    """The program's environment: a wheel's program embeds Python for `--plugin laws.py` and
    finds this package on PYTHONPATH (its own search looks beside a build tree or an install)."""
    env = dict(os.environ)
    if path.parent.name == "bin" and (path.parent.parent / "__init__.py").exists():
        site = str(path.parent.parent.parent)
        env["PYTHONPATH"] = os.pathsep.join(p for p in (site, env.get("PYTHONPATH")) if p)
    return env


def main(argv: Optional[Sequence[str]] = None) -> int:
    """`swarmbox ARGS` and `python -m swarmbox ARGS`: replaces this process with the program, so
    its exit status, signals and output are the program's own."""
    args = list(sys.argv[1:] if argv is None else argv)
    path = program()
    if path is None:
        print("swarmbox: this installation of the Python package has no swarmbox program", file=sys.stderr)
        return 1
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(path, ["swarmbox", *args], environment(path))  # its usage says "swarmbox"
    return 1  # not reached: execve returns only by raising
