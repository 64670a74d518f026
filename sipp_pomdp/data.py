"""Where the shipped data folders are: ``arenas``, ``agents`` and ``sweeps``.

The one lookup for both halves of the package (the arena and the agent import
it; it imports nothing of theirs).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def data_dir(kind: str) -> Path:
    """The folder of shipped data files: ``arenas``, ``agents`` or ``sweeps``.

    In a source checkout (or an editable install) that is the top-level folder;
    in a wheel it is the package ``sipp_pomdp.<kind>_data``.
    """
    checkout = Path(__file__).resolve().parents[1] / kind
    if checkout.is_dir():
        return checkout
    return Path(str(resources.files(f"sipp_pomdp.{kind}_data")))
