"""A wheel keeps libswarmbox.so.N in swarmbox/lib/. Loading it first, by its path, lets the
extension find it whatever rpath the CMake tree it was built in gave the extension (a tree
configured for `cmake --install` points the extension at prefix/lib instead)."""
import ctypes
import pathlib

for _library in sorted((pathlib.Path(__file__).parent / "lib").glob("libswarmbox.so.*")):
    ctypes.CDLL(str(_library))
