"""What `pip install -e .` installs (PEP 660): a .pth that imports a finder, which serves the
package's .py files (and its .pyi stubs) from the source folder and its extension from the build
tree, so Python edits take effect at once and C++ edits after `cmake --build DIR`."""
import pathlib

FINDER = '''"""swarmbox installed for development (pip install -e): written by python/build_backend."""
import importlib.abc
import importlib.util
import sys

SOURCE = {source!r}
BUILD = {build!r}


class _SwarmboxFinder(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name != "swarmbox":
            return None
        return importlib.util.spec_from_file_location(
            name, SOURCE + "/__init__.py", submodule_search_locations=[SOURCE, BUILD])


sys.meta_path.append(_SwarmboxFinder())  # after the path: PYTHONPATH=build/python still wins
'''


def write(root, source_package, build_package):
    """Writes the finder module and the .pth that loads it at start-up into root."""
    root = pathlib.Path(root)
    text = FINDER.format(source=str(source_package), build=str(build_package))
    (root / "_swarmbox_editable.py").write_text(text)
    (root / "_swarmbox_editable.pth").write_text("import _swarmbox_editable\n")
