"""Throughput benchmarks: env, train, atari and peers, one module each (`sipp-pomdp bench KIND`).

Figures are ratios against a baseline measured in the same run, because the machines are
shared and noisy. The modules share only public helpers.
"""
