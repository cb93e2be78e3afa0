"""Drives the project's CMake for the wheel: configure (or reuse) a build tree, build only what
the wheel holds, and install it into a staging folder laid out as the installed package is:
swarmbox/ (the module, .py, .pyi), swarmbox/lib/ (libswarmbox.so.N), swarmbox/bin/swarmbox."""
import os
import pathlib
import re
import shutil
import subprocess
import sys

# what the wheel holds: the library, the program, the module, its .py copies and .pyi stubs
TARGETS = ["swarmbox", "swarmbox_app", "_swarmbox", "swarmbox_python_files",
           "swarmbox_shell_files"]  # the bash completion and man page: cmake --install installs them

# A fresh tree is configured so that every $ORIGIN rpath and the program's own search for the
# package resolve inside the package: prefix = <site>/swarmbox, the package at prefix/../swarmbox.
WHEEL_LAYOUT = [
    "-DCMAKE_INSTALL_LIBDIR=lib",
    "-DCMAKE_INSTALL_BINDIR=bin",
    "-DSWARMBOX_PYTHON_INSTALL_DIR=..",
    "-DSWARMBOX_PYTHON_RPATH=$ORIGIN/lib",
]


def _run(args, **kwargs):
    print("swarmbox_build:", " ".join(str(a) for a in args), file=sys.stderr, flush=True)
    subprocess.run([str(a) for a in args], check=True, stdout=sys.stderr, **kwargs)


def cache(build_dir):
    """CMakeCache.txt's entries as a dict (NAME -> value)."""
    entries = {}
    for line in (pathlib.Path(build_dir) / "CMakeCache.txt").read_text().splitlines():
        m = re.match(r"([A-Za-z_0-9.-]+):[A-Z]+=(.*)$", line)
        if m:
            entries[m.group(1)] = m.group(2)
    return entries


def configure(source, build_dir):
    _run(["cmake", "-S", source, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DSWARMBOX_TESTS=OFF",
          "-DSWARMBOX_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}", *WHEEL_LAYOUT])


def build(source, build_dir):
    """Builds the wheel's targets in build_dir, configuring it first if it is not a CMake tree
    yet; an up-to-date tree is a no-op."""
    build_dir = pathlib.Path(build_dir)
    if not (build_dir / "CMakeCache.txt").exists():
        configure(source, build_dir)
    entries = cache(build_dir)
    home = pathlib.Path(entries.get("CMAKE_HOME_DIRECTORY", source)).resolve()
    if home != pathlib.Path(source).resolve():
        raise RuntimeError(f"{build_dir} is a build of {home}, not of {source}")
    if entries.get("SWARMBOX_PYTHON", "ON").upper() in ("OFF", "0", "FALSE", "NO"):
        raise RuntimeError(f"{build_dir} was configured with -DSWARMBOX_PYTHON=OFF: it has no Python module")
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
    _run(["cmake", "--build", build_dir, "--parallel", jobs, "--target", *TARGETS])
    return entries


def _move_into(src, dst):
    dst.mkdir(parents=True, exist_ok=True)
    for item in src.iterdir():
        target = dst / item.name
        if target.exists() and target.is_dir() and not target.is_symlink():
            shutil.rmtree(target)
        shutil.move(str(item), str(target))


def stage(build_dir, root):
    """Installs build_dir into root/swarmbox and moves what a tree configured otherwise (the
    default layout: lib/, bin/, lib/python3.X/dist-packages/swarmbox) into the wheel's layout.
    Returns the package folder."""
    entries = cache(build_dir)
    package = pathlib.Path(root) / "swarmbox"
    install = pathlib.Path(root) / "_install"
    _run(["cmake", "--install", build_dir, "--prefix", install])
    py_dir = (install / entries.get("SWARMBOX_PYTHON_INSTALL_DIR", ".") / "swarmbox").resolve()
    lib_dir = install / entries.get("CMAKE_INSTALL_LIBDIR", "lib")
    bin_dir = install / entries.get("CMAKE_INSTALL_BINDIR", "bin")
    package.mkdir(parents=True, exist_ok=True)
    if py_dir.exists() and py_dir != package.resolve():
        _move_into(py_dir, package)
    # the library under its SONAME-style name only (a wheel holds no symlinks; the module and
    # the program ask for libswarmbox.so.N)
    (package / "lib").mkdir(exist_ok=True)
    for so in lib_dir.glob("libswarmbox.so.*"):
        if re.fullmatch(r"libswarmbox\.so\.\d+", so.name):
            shutil.copyfile(so.resolve(), package / "lib" / so.name)
    (package / "bin").mkdir(exist_ok=True)
    shutil.copy2(bin_dir / "swarmbox", package / "bin" / "swarmbox")
    shutil.rmtree(install)
    for leftover in ("include", "share"):  # headers and docs of the C++ install: not the wheel's
        shutil.rmtree(package / leftover, ignore_errors=True)
    shutil.rmtree(package / "lib" / "cmake", ignore_errors=True)
    if not list((package / "lib").glob("libswarmbox.so.*")):
        raise RuntimeError(f"cmake --install {build_dir} installed no libswarmbox.so.N")
    return package
