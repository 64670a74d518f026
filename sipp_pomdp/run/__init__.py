"""The run layer: where the arena (and Atari) meet the agent.

``config`` (presets -> one resolved run config; the env and training-loop
settings), ``envs`` (the one env factory and list of env keys; seeds),
``rundir`` (run directories, metrics.csv, checkpoint metadata), ``train``
(the loop), ``evaluate``, ``record`` (videos), ``report``, ``sweep``. Only this package,
``sipp_pomdp.cli`` and ``sipp_pomdp.bench`` import it; the agent and the arena
import nothing of it.
"""
