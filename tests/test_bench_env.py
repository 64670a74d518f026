"""bench env's scaling diagnostics."""

import pytest


def test_lockstep_bound_is_paced_by_the_slowest_copy():
    """Two copies whose slow steps alternate: lockstep runs at 2 / slow, not 1/mean + 1/mean."""
    import numpy as np

    from sipp_pomdp.bench.env import lockstep_bound

    fast, slow = 0.004, 0.008
    a = np.array([fast, slow] * 50)
    b = np.array([slow, fast] * 50)
    assert lockstep_bound([a, b]) == pytest.approx(2 / slow)
    assert lockstep_bound([a, a]) == pytest.approx(2 / a.mean())
    assert lockstep_bound([a, b]) < 1 / a.mean() + 1 / b.mean()
