"""What an arena looks like: lights, the unlit goal material, the fences, the sand floor.

Each object type's own colour is in its catalogue row (``catalogue.py``).

Colours follow Animal-AI's Unity assets (repository Kinds-of-Intelligence-CFI/animal-ai-unity,
cited per value below). Goals there are unlit: their materials have a black base colour and
all their colour in ``_EmissionColor``, so light and shadow do not shade them. MuJoCo's
emission is a scalar added to the lighting (``rgba * (emission + ambient + diffuse * n.l)``,
clamped to 1), so an unlit look is made by a large emission and an rgba scaled down to match:
what reaches the screen is then the target colour within a few percent wherever the sphere
is lit from. ``unlit_rgba`` does that scaling; the targets are the on-screen colours.
"""

from __future__ import annotations

import numpy as np

# ---------------------------------------------------------------- lights (world.py adds them)
HEADLIGHT_AMBIENT = 0.35
HEADLIGHT_DIFFUSE = 0.3
SUN_DIFFUSE = 0.45
SUN_DIR = (0.2, 0.3, -1.0)

# --------------------------------------------------------------------------------- goals
UNLIT_MATERIAL = "unlit"
UNLIT_EMISSION = 10.0  # lighting then moves an unlit colour by at most ~7% (0.75 / 10.7)
_LIGHT_TYPICAL = HEADLIGHT_AMBIENT + 0.5 * (HEADLIGHT_DIFFUSE + SUN_DIFFUSE)  # mid-way lit

# On-screen colours (0-255) of Animal-AI's goals, as issue 13 measured them from its frames.
# Their materials: Assets/Materials/BallGoals/Goal.mat l.119 `_EmissionColor: {r: 0.506,
# g: 0.749, b: 0.255}` (GoodGoal), Obstacle.mat l.119 `{r: 0.623, g: 0.098, b: 0.097}`
# (BadGoal), GoalMulti.mat l.145 `{r: 0.910, g: 0.725, b: 0.137}` (GoodGoalMulti); each with
# `_BaseColor` black and `_ReceiveShadows: 0`. Unity's post-processing brightens and
# desaturates those to the screen values below, which are what the agent's pixels should be.
GOAL_SCREEN_RGB = {
    "GoodGoal": (189, 225, 139),
    "GoodGoalMulti": (245, 222, 105),
    "BadGoal": (207, 92, 91),
}


def unlit_rgba(screen_rgb: tuple[int, int, int], alpha: float = 1.0) -> tuple[float, ...]:
    """The geom rgba that, with the ``unlit`` material, shows ``screen_rgb`` on screen."""
    scale = 255.0 * (UNLIT_EMISSION + _LIGHT_TYPICAL)
    return (*(c / scale for c in screen_rgb), alpha)


# ------------------------------------------------------------- transparent walls, tunnels
TRANSPARENT_ALPHA = 0.3

# --------------------------------------------------------------------------- outer fences
# Near-white and lit, a little self-lit: the fence material
# Assets/Materials/Fences/Mats/T2/V1_T2_S2_Simple.mat (m_Colors) has `_BaseColor: {r: 1,
# g: 1, b: 1}` and `_EmissionColor: {r: 0.2, g: 0.2, b: 0.2}`.
OUTER_WALL_RGBA = (0.9, 0.9, 0.88, 1.0)  # head-on ~(248, 248, 243), edge-on ~(150, 150, 147)
OUTER_WALL_MATERIAL = "fence"
OUTER_WALL_EMISSION = 0.3

# ------------------------------------------------------------------------------- the floor
# A sand-coloured floor with grain and blotches, so that moving over it shows in the frames.
FLOOR_TEXTURED = True  # False draws the floor flat FLOOR_RGB (regenerate the reference frames then)
FLOOR_MATERIAL = "sand"
FLOOR_TEXTURE = "sand"
FLOOR_RGB = (0.78, 0.70, 0.54)  # the sand's mean colour, before lighting
FLOOR_TEXELS = 128  # texture width and height
FLOOR_TILE = 4.0  # arena units per texture repeat
FLOOR_SEED = 0  # the texture is the same in every build, so MjrContexts are reused


def sand_texture(size: int = FLOOR_TEXELS, seed: int = FLOOR_SEED) -> np.ndarray:
    """A tileable (size, size, 3) uint8 sand texture: per-texel grain over soft blotches."""
    rng = np.random.default_rng(seed)
    shade = 0.06 * rng.standard_normal((size, size))  # grain
    for cells, amp in ((8, 0.10), (32, 0.06)):  # blotches: smooth noise on a coarse grid
        grid = rng.standard_normal((cells, cells))
        t = np.arange(size) * cells / size
        i0 = np.floor(t).astype(int)
        f = t - i0
        f = f * f * (3 - 2 * f)  # smoothstep, so cells blend without seams
        i1 = (i0 + 1) % cells  # wraps: the texture tiles
        rows = grid[i0] * (1 - f)[:, None] + grid[i1] * f[:, None]
        shade += amp * (rows[:, i0] * (1 - f) + rows[:, i1] * f)
    rgb = np.asarray(FLOOR_RGB)[None, None, :] * (1.0 + shade[..., None])
    return np.clip(np.round(rgb * 255), 0, 255).astype(np.uint8)
