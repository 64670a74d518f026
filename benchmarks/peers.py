"""Agent steps/s of the arena tasks beside Memory Maze and Miniworld, in one run.

The same as `sipp-pomdp bench peers`; needs the bench extra
(`pip install 'sipp-pomdp[bench]'`). Example, the full table as CSV:

    python benchmarks/peers.py --csv peers.csv
"""

import argparse
import sys

from sipp_pomdp.bench import peers

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    peers.add_arguments(parser)
    sys.exit(peers.run(parser.parse_args()))
