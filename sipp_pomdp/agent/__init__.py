"""The learning half: Nature-CNN PPO with SIPP's REPLAY and RND as options.

Modules: ``networks`` (actor-critic), ``storage`` (rollout batch), ``ppo``
(the algorithm), ``advantages`` (GAE), ``replay`` (REPLAY: the draw, and the
one object PPO asks), ``imitation`` (REPLAY's buffer, recorder and playback),
``exploration`` (the RND seam) and ``rnd`` (its networks), ``sil`` (the SIL-PPO
seam), ``memory`` (the recurrent core and its seam), ``slots`` (the interface of
the env slots PPO is handed; the slots are sipp_pomdp.vector's), ``config`` (its
hyperparameters, typed), ``checkpoint``, ``precision``. Nothing here starts a
process or touches an env. This package's top level imports nothing heavy.
"""

from __future__ import annotations


def load_policy(path_or_run_dir, device: str = "cpu"):
    """(policy, config) from a run directory or a checkpoint file.

    ``policy.act(obs_batch_uint8, deterministic=False) -> np.ndarray`` takes
    observations as the vector env gives them, (N, 4, 84, 84, 3) or (N, 4, 84, 84).
    """
    # here: networks imports torch, and cheap commands (--help) import this package
    from sipp_pomdp.agent import checkpoint
    from sipp_pomdp.agent.networks import ActorCritic, Policy

    state = checkpoint.load(checkpoint.find_checkpoint(path_or_run_dir), map_location=device)
    model = ActorCritic(tuple(state["obs_shape"]), state["num_actions"], intrinsic_value=state["intrinsic_value"],
                        channels_last=str(device).startswith("cpu"),
                        memory=state["config"]["agent"].get("ppo", {}).get("memory", "none"))  # none before it
    model.load_state_dict(checkpoint.model_state(state))
    return Policy(model.to(device)), state["config"]
