"""Fixed states render as the stored reference frames, within a tolerance.

A renderer change that alters what the agent sees (colours, lighting, texture sampling,
camera, geometry) fails here; rounding-level differences pass. The states and the frames
come from tools/make_reference_frames.py. After an intended change of the look, the camera,
the dynamics or the task files, regenerate and commit them with one command (and look at
the PNG it writes):

    MUJOCO_GL=egl python tools/make_reference_frames.py --png /tmp/reference_frames.png

Tolerances, per frame, chosen from what small real changes do to these frames:
- ``MEAN_TOL``: the mean absolute difference of each channel (0-255) at most 0.75. The
  headlight's ambient +10% moves the frames' channel means by 4.1-5.9, trilinear instead
  of nearest floor sampling by up to 1.6, the sun turned ~3 degrees by 0.4-1.2, the good
  goal's colour +10/255 by 1.0 in the close-up; values rounding one level apart on every
  third pixel, as another float path might, move it by about 0.3.
- ``PIXEL_TOL``, ``SHARE_TOL``: at most 0.5% of the pixels (35 of 7056) differ by more
  than 24 in any channel: an edge shifted by a pixel here and there passes, a moved object
  or camera does not.
"""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("make_reference_frames", REPO / "tools" / "make_reference_frames.py")
make_reference_frames = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = make_reference_frames  # dataclasses look their module up there
_spec.loader.exec_module(make_reference_frames)

MEAN_TOL = 0.75
PIXEL_TOL = 24
SHARE_TOL = 0.005
REGENERATE = "regenerate with `MUJOCO_GL=egl python tools/make_reference_frames.py` if the change is intended"


def frame_difference(frame: np.ndarray, reference: np.ndarray) -> tuple[float, float]:
    """(largest per-channel mean absolute difference, share of pixels off by more than PIXEL_TOL)."""
    d = np.abs(frame.astype(np.int16) - reference.astype(np.int16))
    return float(d.reshape(-1, 3).mean(0).max()), float((d.max(-1) > PIXEL_TOL).mean())


@pytest.fixture(scope="module")
def references():
    with np.load(make_reference_frames.OUT) as data:
        return {name: data[name] for name in data.files}


def test_references_cover_exactly_the_states(references):
    assert sorted(references) == sorted(s.name for s in make_reference_frames.STATES), REGENERATE


@pytest.mark.parametrize("state", make_reference_frames.STATES, ids=lambda s: s.name)
def test_frame_matches_reference(state, references):
    frame = make_reference_frames.render(state)
    assert frame.shape == (84, 84, 3) and frame.dtype == np.uint8
    mean, share = frame_difference(frame, references[state.name])
    assert mean <= MEAN_TOL and share <= SHARE_TOL, (
        f"{state.name}: mean |diff| per channel {mean:.2f} (tolerance {MEAN_TOL}), "
        f"{share:.2%} of pixels off by > {PIXEL_TOL} (tolerance {SHARE_TOL:.1%}); {REGENERATE}")


def test_tolerance_passes_rounding_and_catches_a_shifted_view(references):
    """The check itself: one-level noise on a third of the pixels passes; a view one pixel over fails."""
    ref = references["goal-reset"]
    rng = np.random.default_rng(0)
    noisy = np.clip(ref.astype(int) + (rng.random(ref.shape) < 1 / 3) * rng.choice([-1, 1], ref.shape), 0, 255)
    mean, share = frame_difference(noisy.astype(np.uint8), ref)
    assert mean <= MEAN_TOL and share <= SHARE_TOL
    mean, share = frame_difference(np.roll(references["palette-fast"], 1, axis=1), references["palette-fast"])
    assert mean > MEAN_TOL or share > SHARE_TOL
