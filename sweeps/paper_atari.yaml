# The SIPP paper's Atari table: RND and RND+SIPP on three hard-exploration
# games at the paper's budget (the presets' 500M live steps = 2B frames,
# 128 envs). The paper's table gives no seed count here; three seeds each.
# On a CPU try it short:  sipp-pomdp sweep paper_atari --steps 500000 --out runs/paper_atari_2M
# On GPUs:                sipp-pomdp sweep paper_atari --cores-per-run 8 --gpus-per-run 1

atari: [Gravitar, Venture, Solaris]
agents: [atari_rnd, atari_rnd_sipp]
seeds: [0, 1, 2]
budget: 500000000         # live agent steps = 2 billion frames at frame-skip 4 (paper)
set:
  train.precision: fp32     # one precision per grid (issue 49): auto gives bf16 on AVX-512-BF16 CPUs only
num_envs: 128             # the presets' value (CleanRL)
out: runs/paper_atari
