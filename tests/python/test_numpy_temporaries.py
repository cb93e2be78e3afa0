"""Importing swarmbox keeps numpy's temporaries on the heap (python/src/allocator.cpp): freed arrays
of a few hundred KB stay with the process for the next step's law instead of going back to the
system and being faulted in again. Each case runs in a fresh interpreter: the setting is
process-wide and made once, at import."""
import os
import subprocess
import sys

import pytest

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's allocator")

# ten 320 KB arrays made and freed three times, as a 10,000-robot numpy law's temporaries are; then
# what the heap keeps free at its top (glibc's mallinfo2().keepcost)
HEAP_KEPT = """
import ctypes, numpy as np, swarmbox._swarmbox as s
class MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in
                ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks", "fordblks", "keepcost")]
libc = ctypes.CDLL(None)
libc.mallinfo2.restype = MallInfo2
for _ in range(3):
    arrays = [np.ones(40_000) for _ in range(10)]
    del arrays
print(s._malloc_tuned, libc.mallinfo2().keepcost)
"""


def heap_kept(**environment):
    env = {k: v for k, v in os.environ.items() if not k.startswith("MALLOC_") and k != "GLIBC_TUNABLES"}
    env.update(environment)
    done = subprocess.run([sys.executable, "-c", HEAP_KEPT], env=env, capture_output=True, text=True, check=True)
    tuned, kept = done.stdout.split()
    return tuned == "True", int(kept)


def test_the_freed_temporaries_stay_on_the_heap():
    tuned, kept = heap_kept()
    assert tuned
    assert kept >= 3_000_000  # the ten arrays' 3.2 MB, ready for the next step


def test_glibc_as_it_was_when_asked_or_when_the_user_tuned_it():
    tuned, kept = heap_kept(SWARMBOX_TUNE_MALLOC="0")
    assert not tuned
    assert kept < 1_000_000  # glibc's default trims the top: the same arrays go back to the system
    for name, value in [("MALLOC_TOP_PAD_", "131072"), ("GLIBC_TUNABLES", "glibc.malloc.trim_threshold=131072")]:
        tuned, _ = heap_kept(**{name: value})
        assert not tuned, name
