"""`python -m swarmbox ARGS` runs the swarmbox program with ARGS (as the `swarmbox` command does)."""
import sys

from ._program import main

if __name__ == "__main__":
    sys.exit(main())
