"""Vector envs beside the envs: the pausable env slots the learner steps (``slots``) and
``SharedVectorEnv``, a Gymnasium vector env built on them (``shared``).

``slots`` steps N single envs one by one so that a slot can pause (REPLAY plays a stored
episode meanwhile); the run layer builds them and hands them to the learner
(sipp_pomdp.agent.ppo.PPO), which knows them only by the interface in
sipp_pomdp.agent.slots. Nothing here knows the learner.
"""

from __future__ import annotations

from sipp_pomdp.vector.shared import SharedVectorEnv

__all__ = ["SharedVectorEnv"]
