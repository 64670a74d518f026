"""sipp-pomdp: pixel POMDP benchmarks and the SIPP reference agent.

Importing this package registers the arena environments with Gymnasium
(``SippPOMDP/Goal-v0`` and friends); it imports nothing heavy.
"""

__version__ = "0.1.0"

from sipp_pomdp import registration as _registration  # noqa: E402,F401
