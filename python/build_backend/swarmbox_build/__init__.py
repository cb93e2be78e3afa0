"""The PEP 517 / PEP 660 build backend of swarmbox (pyproject.toml: backend-path python/build_backend):
the wheel is what the project's CMake builds and installs, laid out as one package.

Reuse a built tree (CI: no second build): pip install --no-build-isolation
--config-settings=build-dir=$PWD/build . (or SWARMBOX_BUILD_DIR=build); otherwise it configures and
builds a Release tree without tests in a temporary folder."""
import os
import pathlib
import re
import shutil
import tempfile
import tomllib

from . import cmake, editable, wheel

SOURCE = pathlib.Path(__file__).resolve().parents[3]  # python/build_backend/swarmbox_build/ -> the root


def _project():
    return tomllib.loads((SOURCE / "pyproject.toml").read_text())


def _version():
    text = (SOURCE / "CMakeLists.txt").read_text()
    m = re.search(r"project\(\s*swarmbox\s+VERSION\s+([0-9][0-9.]*)", text)
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(swarmbox VERSION x.y.z)")
    return m.group(1)


def _build_dir(config_settings, default=None):
    chosen = (config_settings or {}).get("build-dir") or os.environ.get("SWARMBOX_BUILD_DIR") or default
    return pathlib.Path(chosen).resolve() if chosen else None


def _dist_info(folder):
    project = _project()["project"]
    readme = SOURCE / project.get("readme", "README.md")
    text = wheel.metadata(project, _version(), readme.read_text() if readme.exists() else "")
    return wheel.write_dist_info(folder, project["name"], _version(), text, wheel.entry_points(project),
                                 SOURCE / "LICENSE")


def get_requires_for_build_wheel(config_settings=None):
    return []  # cmake, a compiler and pybind11 come from Debian (scripts/setup.sh)


get_requires_for_build_editable = get_requires_for_build_wheel


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    return _dist_info(metadata_directory).name


prepare_metadata_for_build_editable = prepare_metadata_for_build_wheel


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    with tempfile.TemporaryDirectory(prefix="swarmbox-wheel-") as tmp:
        build_dir = _build_dir(config_settings)
        if build_dir is None:
            build_dir = pathlib.Path(tmp) / "build"
        cmake.build(SOURCE, build_dir)
        root = pathlib.Path(tmp) / "root"
        cmake.stage(build_dir, root)
        _dist_info(root)
        return wheel.pack(root, wheel_directory, "swarmbox", _version())


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    default = SOURCE / _project()["tool"]["swarmbox-build"]["editable-build-dir"]
    build_dir = _build_dir(config_settings, default)
    cmake.build(SOURCE, build_dir)
    with tempfile.TemporaryDirectory(prefix="swarmbox-editable-") as tmp:
        root = pathlib.Path(tmp)
        editable.write(root, SOURCE / "python" / "swarmbox", build_dir / "python" / "swarmbox")
        _dist_info(root)
        return wheel.pack(root, wheel_directory, "swarmbox", _version())


def build_sdist(sdist_directory, config_settings=None):
    """The tracked sources as NAME-VERSION.tar.gz (git ls-files), for tools that want one."""
    import subprocess
    import tarfile
    name = f"swarmbox-{_version()}"
    files = subprocess.run(["git", "-C", str(SOURCE), "ls-files", "-z"], check=True,
                           capture_output=True).stdout.decode().split("\0")
    with tarfile.open(pathlib.Path(sdist_directory) / f"{name}.tar.gz", "w:gz") as tar:
        for f in filter(None, files):
            if (SOURCE / f).is_file():
                tar.add(SOURCE / f, arcname=f"{name}/{f}")
        with tempfile.TemporaryDirectory() as tmp:
            info = pathlib.Path(tmp) / "PKG-INFO"
            shutil.copyfile(_dist_info(tmp) / "METADATA", info)
            tar.add(info, arcname=f"{name}/PKG-INFO")
    return f"{name}.tar.gz"
