"""Offscreen rendering of an arena: the agent's eye and the overhead view.

One renderer per env for its lifetime: the GL context is made once, and the
``MjrContext`` (meshes and textures on the GPU, ~25 ms to build) is kept
across resets whenever the new model's meshes and textures are the same,
which they are when only positions, rotations, sizes of primitives and
colours change. Only what the agent sees is rendered, once per agent step.
"""

from __future__ import annotations

import hashlib

import mujoco
import numpy as np

from sipp_pomdp.arena import gl
from sipp_pomdp.arena.world import AGENT_GEOM_GROUP, HIDDEN_GEOM_GROUP


def _render_assets_key(model: mujoco.MjModel) -> str:
    h = hashlib.blake2b(digest_size=16)
    for arr in (model.mesh_vert, model.mesh_face, model.mesh_vertadr, model.tex_data, model.tex_width):
        h.update(np.ascontiguousarray(arr).tobytes())
    h.update(bytes([int(model.vis.quality.offsamples)]))
    h.update(int(model.vis.quality.shadowsize).to_bytes(4, "little"))
    return h.hexdigest()


def _sample_textures_nearest(mjr: mujoco.MjrContext) -> None:
    """Sample 2D textures from the nearest mipmap level's nearest texel.

    MuJoCo uploads them trilinear (GL_LINEAR_MIPMAP_LINEAR), which on llvmpipe made the
    sand floor cost 9-26% of an 84x84 eye frame; nearest-of-nearest-mipmap about half as
    much and, being mipmapped, it does not sparkle in the distance
    (tools/profile_floor_texture.py measures it).
    """
    from OpenGL import GL  # here: PyOpenGL binds its platform at first import (gl.create_context sets it)

    for i in range(mjr.ntexture):
        if mjr.textureType[i] == mujoco.mjtTexture.mjTEXTURE_2D:
            GL.glBindTexture(GL.GL_TEXTURE_2D, int(mjr.texture[i]))
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST_MIPMAP_NEAREST)
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)


class ArenaRenderer:
    def __init__(self, max_width: int, max_height: int, fast_textures: bool = True):
        """``fast_textures``: nearest-texel sampling (training); False keeps MuJoCo's trilinear (videos)."""
        self.gl_context, self.backend = gl.create_context(max_width, max_height)
        self.fast_textures = fast_textures
        self._mjr: mujoco.MjrContext | None = None
        self._assets_key: str | None = None
        self._scene: mujoco.MjvScene | None = None
        self._model: mujoco.MjModel | None = None
        self._option = mujoco.MjvOption()
        self._option_eye = mujoco.MjvOption()
        self._option_eye.geomgroup[AGENT_GEOM_GROUP] = 0
        for option in (self._option, self._option_eye):  # collision-only geoms, such as the floor plane
            option.geomgroup[HIDDEN_GEOM_GROUP] = 0
        self._perturb = mujoco.MjvPerturb()
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._buffers: dict[tuple[int, int], tuple[mujoco.MjrRect, np.ndarray]] = {}
        self.contexts_built = 0  # how many MjrContexts this renderer has made (tests check reuse)

    def set_model(self, model: mujoco.MjModel) -> None:
        """Point the renderer at a (new) model, rebuilding GPU assets only if they differ."""
        self._make_current()
        key = _render_assets_key(model)
        if self._mjr is None or key != self._assets_key:
            if self._mjr is not None:
                self._mjr.free()
            self._mjr = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
            mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._mjr)
            if self.fast_textures:
                _sample_textures_nearest(self._mjr)
            self._assets_key = key
            self.contexts_built += 1
        if self._scene is None or self._model is None or model.ngeom > self._model.ngeom:
            self._scene = mujoco.MjvScene(model, maxgeom=max(500, 2 * model.ngeom + 50))
        self._model = model

    def _make_current(self) -> None:
        """Make this renderer's GL context current, every time.

        Caching "already current" is unsafe: freeing another context (another
        env closed or garbage-collected, or any other GL user in the process)
        can unbind ours, and GL calls without a current context draw nothing
        and raise nothing. The call costs about 1% of a frame.
        """
        self.gl_context.make_current()

    def render_parts(self, eye: bool = False) -> tuple[mujoco.MjvScene, mujoco.MjrContext, mujoco.MjvOption]:
        """The scene, GPU context and view options ``render`` uses, with this context made current:
        for a loop that draws exactly what ``render`` draws without its Python (``bench env``'s raw limit)."""
        self._make_current()
        return self._scene, self._mjr, self._option_eye if eye else self._option

    def render(self, data: mujoco.MjData, camera_id: int, width: int, height: int,
               eye: bool = False) -> np.ndarray:
        """An RGB uint8 (height, width, 3) image, top row first; ``eye`` hides the agent's ball."""
        self._make_current()
        self._camera.fixedcamid = camera_id
        mujoco.mjv_updateScene(self._model, data, self._option_eye if eye else self._option,
                               self._perturb, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        target = self._buffers.get((width, height))
        if target is None:
            target = self._buffers[(width, height)] = (
                mujoco.MjrRect(0, 0, width, height), np.empty((height, width, 3), dtype=np.uint8))
        viewport, buf = target
        mujoco.mjr_render(viewport, self._scene, self._mjr)
        mujoco.mjr_readPixels(buf, None, viewport, self._mjr)
        return buf[::-1].copy()

    def __del__(self):
        # An env dropped without close(): free GL state with our own context current.
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown can take GL away first
            pass

    def close(self) -> None:
        if getattr(self, "_mjr", None) is not None:
            # GL object names are per context: freeing with another env's context
            # current would delete that env's framebuffer and textures instead.
            self._make_current()
            self._mjr.free()
            self._mjr = None
        if getattr(self, "gl_context", None) is not None:
            try:
                self.gl_context.free()
            except Exception:  # noqa: BLE001 - freeing at interpreter exit can fail harmlessly
                pass
            self.gl_context = None
