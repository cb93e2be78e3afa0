#!/usr/bin/env bash
# The Python package as users get it (issue 24): `pip install .` into a fresh venv through the
# in-tree build backend, reusing the CMake tree already built (no second build), then the
# console script, `python -m swarmbox`, mypy --strict on the examples, the example notebook, signatures,
# and `pip install -e .`; then `pip install .` of a clean export (git archive), built afresh. No
# network: Debian's packages only (pip --no-index).
#
#   scripts/python_packaging_test.sh [BUILD_DIR]     (default: build, as CI builds it)
set -euo pipefail
cd "$(dirname "$0")/.."
SOURCE=$PWD
BUILD=$(realpath "${1:-build}")
PY=/usr/bin/python3  # Debian's: it has numpy, mypy, nbconvert (another python3 may come first on PATH)
[ -f "$BUILD/CMakeCache.txt" ] || { echo "no CMake tree at $BUILD: build it first (scripts/build.sh)" >&2; exit 1; }
VERSION=$(sed -nE 's/^project\(swarmbox VERSION ([0-9.]+).*/\1/p' CMakeLists.txt)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
step() { printf '\n== %s\n' "$*"; }
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PYDEVD_DISABLE_FILE_VALIDATION=1

step "the wheel, from $BUILD"
"$PY" -m venv --system-site-packages "$work/venv"
V=$work/venv/bin
"$V/pip" wheel --no-build-isolation --no-deps --config-settings=build-dir="$BUILD" -w "$work/dist" . >"$work/wheel.log" 2>&1 \
  || { cat "$work/wheel.log"; exit 1; }
wheel=$(ls "$work"/dist/swarmbox-"$VERSION"-*.whl)
"$PY" - "$wheel" <<'PYEOF'
# what a wheel must hold, and RECORD's hashes of it
import base64, hashlib, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
names = set(z.namelist())
for need in ["swarmbox/__init__.py", "swarmbox/__main__.py", "swarmbox/py.typed", "swarmbox/_swarmbox.pyi",
             "swarmbox/bin/swarmbox", "swarmbox/lib/libswarmbox.so.0"]:
    assert need in names, f"the wheel lacks {need}"
assert any(n.startswith("swarmbox/_swarmbox.cpython-") and n.endswith(".so") for n in names)
# the hand-kept stubs (python/swarmbox/_swarmbox.pyi, checked against the module by
# tests/python/test_stubs.py) and the types they name, as written: the extension's own methods
stubs = z.read("swarmbox/_swarmbox.pyi").decode()
assert stubs == open("python/swarmbox/_swarmbox.pyi").read(), stubs[:400]
assert "    def run(self, controller: Optional[Callable[" in stubs and "class Summary(" in z.read("swarmbox/_types.py").decode()
info = next(n.split("/")[0] for n in names if n.endswith(".dist-info/RECORD"))
meta = z.read(f"{info}/METADATA").decode()
assert "Name: swarmbox" in meta and "Requires-Dist: numpy" in meta, meta[:300]
assert "swarmbox = swarmbox._program:main" in z.read(f"{info}/entry_points.txt").decode()
for row in z.read(f"{info}/RECORD").decode().splitlines():
    name, digest, size = row.rsplit(",", 2)
    if digest:
        data = z.read(name)
        assert digest == "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode(), name
        assert int(size) == len(data), name
assert z.getinfo("swarmbox/bin/swarmbox").external_attr >> 16 & 0o111, "the program is not executable"
print(sys.argv[1].rsplit("/", 1)[1], "holds", len(names), "files; RECORD matches")
PYEOF

step "pip install (the same tree, through pip install .)"
"$V/pip" install --no-build-isolation --config-settings=build-dir="$BUILD" . >"$work/install.log" 2>&1 \
  || { cat "$work/install.log"; exit 1; }
cd "$work"  # away from the sources: what is imported is what pip installed
"$V/python" -c "import swarmbox, sys; assert swarmbox.__file__.startswith(sys.prefix), swarmbox.__file__; print(swarmbox.__version__, swarmbox.__file__)"
test "$("$V/swarmbox" --version)" = "swarmbox $VERSION"
test "$("$V/python" -m swarmbox --version)" = "swarmbox $VERSION"
set +e; "$V/swarmbox" check "$work/no_such_world.yaml" 2>/dev/null; status=$?; set -e
test "$status" = 2 || { echo "swarmbox check of a missing file exited $status, not 2" >&2; exit 1; }
# the wheel's program runs a Python law in its embedded interpreter, with the wheel's package
"$V/swarmbox" run "$SOURCE/examples/python/consensus_path.yaml" --plugin "$SOURCE/examples/python/consensus.py" \
  --set time.duration=2 --out "$work/plugin_run" >/dev/null
test -f "$work/plugin_run/summary.json"
echo "swarmbox, python -m swarmbox, exit status, --plugin laws.py: ok"

step "signatures and docstrings"
"$V/python" - <<'PYEOF'
import inspect
import typing
import swarmbox as sb
sig = inspect.signature(sb.Simulation.run)
assert list(sig.parameters)[:4] == ["self", "controller", "out", "record"], sig
print("Simulation.run", sig)
print("Simulation", inspect.signature(sb.Simulation))
for name in sb.__all__:
    obj = getattr(sb, name)
    if typing.get_origin(obj) is not None:
        continue  # a type alias (sb.Law, sb.RunView): nothing to call
    members = [obj] if not isinstance(obj, type) else \
        [getattr(obj, m) for m in vars(obj) if not m.startswith("_") and callable(getattr(obj, m))]
    for f in members:
        if isinstance(obj, type) and issubclass(obj, Exception):
            continue
        assert (f.__doc__ or "").strip(), f"{name}.{getattr(f, '__name__', '')} has no docstring"
        if not isinstance(f, type):
            inspect.signature(f)
print("every public function has a docstring and a signature")
PYEOF

step "mypy --strict on examples/python (the wheel's stubs and py.typed)"
cd "$SOURCE"
"$V/python" -m mypy --cache-dir="$work/mypy" --strict examples/python/*.py

step "the example notebook"
# its kernel is this venv's python (Debian's python3 kernel is /usr/bin/python3, without the wheel)
"$V/python" -m ipykernel install --sys-prefix --name python3 >/dev/null
"$V/python" -m nbconvert --to notebook --execute examples/notebooks/consensus.ipynb \
  --output-dir "$work/notebook" --ExecutePreprocessor.timeout=300 2>&1 | grep -v "frozen modules\|PYDEVD\|Debugging will"
grep -q 'data:image/png;base64' "$work/notebook/consensus.ipynb"
grep -q '<video' "$work/notebook/consensus.ipynb"
echo "executed: its figures and video are inline"

step "pip install -e . (the same tree)"
"$PY" -m venv --system-site-packages "$work/dev"
"$work/dev/bin/pip" install --no-build-isolation --config-settings=build-dir="$BUILD" -e . >"$work/editable.log" 2>&1 \
  || { cat "$work/editable.log"; exit 1; }
cd "$work"
"$work/dev/bin/python" -c "
import swarmbox, swarmbox._swarmbox as ext
assert swarmbox.__file__ == '$SOURCE/python/swarmbox/__init__.py', swarmbox.__file__
assert ext.__file__.startswith('$BUILD/'), ext.__file__
print('editable: the sources', swarmbox.__file__, 'and the extension', ext.__file__)"
test "$("$work/dev/bin/swarmbox" --version)" = "swarmbox $VERSION"
step "pip install . of a clean export, built afresh: what a new user's pip does (no tree reused)"
# the tree above was built by CMake's ALL: a wheel build that makes only its own targets, from
# nothing, is the one that finds an install step expecting a file nobody built
mkdir "$work/export"
git -C "$SOURCE" archive --format=tar HEAD | tar -x -C "$work/export"
"$PY" -m venv --system-site-packages "$work/fresh"
CMAKE_BUILD_PARALLEL_LEVEL=$(nproc) "$work/fresh/bin/pip" install --no-build-isolation "$work/export" \
  >"$work/fresh.log" 2>&1 || { tail -n 80 "$work/fresh.log"; exit 1; }
cd "$work"
"$work/fresh/bin/python" -c "import swarmbox, sys; assert swarmbox.__file__.startswith(sys.prefix), swarmbox.__file__"
test "$("$work/fresh/bin/swarmbox" --version)" = "swarmbox $VERSION"
"$work/fresh/bin/swarmbox" run "$SOURCE/worlds/consensus_graph_path.yaml" --set time.duration=1 --out "$work/fresh_run" -q
test -f "$work/fresh_run/summary.json"
echo "a fresh wheel from $(du -sh "$work/export" | cut -f1) of sources: installed and runs"

step "python packaging: all passed"
