# state_dict keys, shapes and seeded initial values of the networks, written by the code before
# issue 16 shared the Nature CNN trunk; old checkpoints load only while these hold.
actor_critic_rgb_int:
  trunk.0.weight:
    shape: [32, 12, 8, 8]
    sum: -10.651878
    abs_sum: 1002.842567
  trunk.0.bias:
    shape: [32]
    sum: 0.0
    abs_sum: 0.0
  trunk.2.weight:
    shape: [64, 32, 4, 4]
    sum: 2.761708
    abs_sum: 1632.366799
  trunk.2.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  trunk.4.weight:
    shape: [64, 64, 3, 3]
    sum: -19.765947
    abs_sum: 1735.64225
  trunk.4.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  trunk.7.weight:
    shape: [512, 3136]
    sum: -21.436212
    abs_sum: 32344.419903
  trunk.7.bias:
    shape: [512]
    sum: 0.0
    abs_sum: 0.0
  policy.weight:
    shape: [7, 512]
    sum: 0.014306
    abs_sum: 1.267726
  policy.bias:
    shape: [7]
    sum: 0.0
    abs_sum: 0.0
  value.weight:
    shape: [1, 512]
    sum: 0.392631
    abs_sum: 18.217824
  value.bias:
    shape: [1]
    sum: 0.0
    abs_sum: 0.0
  value_int.weight:
    shape: [1, 512]
    sum: -0.489173
    abs_sum: 18.163136
  value_int.bias:
    shape: [1]
    sum: 0.0
    abs_sum: 0.0
actor_critic_gray:
  trunk.0.weight:
    shape: [32, 4, 8, 8]
    sum: -11.667526
    abs_sum: 578.132719
  trunk.0.bias:
    shape: [32]
    sum: 0.0
    abs_sum: 0.0
  trunk.2.weight:
    shape: [64, 32, 4, 4]
    sum: -10.422901
    abs_sum: 1637.606369
  trunk.2.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  trunk.4.weight:
    shape: [64, 64, 3, 3]
    sum: -1.13089
    abs_sum: 1733.236737
  trunk.4.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  trunk.7.weight:
    shape: [512, 3136]
    sum: -25.503312
    abs_sum: 32363.717943
  trunk.7.bias:
    shape: [512]
    sum: 0.0
    abs_sum: 0.0
  policy.weight:
    shape: [18, 512]
    sum: -0.009803
    abs_sum: 3.245997
  policy.bias:
    shape: [18]
    sum: 0.0
    abs_sum: 0.0
  value.weight:
    shape: [1, 512]
    sum: 0.712256
    abs_sum: 17.868639
  value.bias:
    shape: [1]
    sum: 0.0
    abs_sum: 0.0
rnd_rgb:
  obs_mean:
    shape: [3, 84, 84]
    sum: 0.0
    abs_sum: 0.0
  obs_var:
    shape: [3, 84, 84]
    sum: 21168.0
    abs_sum: 21168.0
  obs_count:
    shape: []
    sum: 0.0001
    abs_sum: 0.0001
  target.0.weight:
    shape: [32, 3, 8, 8]
    sum: 1.82192
    abs_sum: 501.875971
  target.0.bias:
    shape: [32]
    sum: 0.0
    abs_sum: 0.0
  target.2.weight:
    shape: [64, 32, 4, 4]
    sum: -11.484881
    abs_sum: 1634.622712
  target.2.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  target.4.weight:
    shape: [64, 64, 3, 3]
    sum: 7.196659
    abs_sum: 1735.678835
  target.4.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  target.7.weight:
    shape: [512, 3136]
    sum: -7.561657
    abs_sum: 32362.692652
  target.7.bias:
    shape: [512]
    sum: 0.0
    abs_sum: 0.0
  predictor.0.weight:
    shape: [32, 3, 8, 8]
    sum: 14.723639
    abs_sum: 499.414517
  predictor.0.bias:
    shape: [32]
    sum: 0.0
    abs_sum: 0.0
  predictor.2.weight:
    shape: [64, 32, 4, 4]
    sum: -8.023379
    abs_sum: 1631.871085
  predictor.2.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  predictor.4.weight:
    shape: [64, 64, 3, 3]
    sum: -11.026728
    abs_sum: 1733.310291
  predictor.4.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  predictor.7.weight:
    shape: [512, 3136]
    sum: 8.605216
    abs_sum: 32350.206136
  predictor.7.bias:
    shape: [512]
    sum: 0.0
    abs_sum: 0.0
  predictor.9.weight:
    shape: [512, 512]
    sum: 18.273514
    abs_sum: 13086.724261
  predictor.9.bias:
    shape: [512]
    sum: 0.0
    abs_sum: 0.0
  predictor.11.weight:
    shape: [512, 512]
    sum: -0.104452
    abs_sum: 13076.155582
  predictor.11.bias:
    shape: [512]
    sum: 0.0
    abs_sum: 0.0
rnd_gray:
  obs_mean:
    shape: [1, 84, 84]
    sum: 0.0
    abs_sum: 0.0
  obs_var:
    shape: [1, 84, 84]
    sum: 7056.0
    abs_sum: 7056.0
  obs_count:
    shape: []
    sum: 0.0001
    abs_sum: 0.0001
  target.0.weight:
    shape: [32, 1, 8, 8]
    sum: -0.914407
    abs_sum: 290.471588
  target.0.bias:
    shape: [32]
    sum: 0.0
    abs_sum: 0.0
  target.2.weight:
    shape: [64, 32, 4, 4]
    sum: 21.668592
    abs_sum: 1632.870104
  target.2.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  target.4.weight:
    shape: [64, 64, 3, 3]
    sum: 17.949965
    abs_sum: 1737.027499
  target.4.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  target.7.weight:
    shape: [64, 3136]
    sum: -6.64462
    abs_sum: 4042.788208
  target.7.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  predictor.0.weight:
    shape: [32, 1, 8, 8]
    sum: 3.291789
    abs_sum: 292.187656
  predictor.0.bias:
    shape: [32]
    sum: 0.0
    abs_sum: 0.0
  predictor.2.weight:
    shape: [64, 32, 4, 4]
    sum: -7.224238
    abs_sum: 1639.174171
  predictor.2.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  predictor.4.weight:
    shape: [64, 64, 3, 3]
    sum: 3.073542
    abs_sum: 1733.406082
  predictor.4.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  predictor.7.weight:
    shape: [64, 3136]
    sum: 4.580327
    abs_sum: 4043.770268
  predictor.7.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  predictor.9.weight:
    shape: [64, 64]
    sum: -11.109388
    abs_sum: 578.080275
  predictor.9.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
  predictor.11.weight:
    shape: [64, 64]
    sum: 11.806592
    abs_sum: 578.862712
  predictor.11.bias:
    shape: [64]
    sum: 0.0
    abs_sum: 0.0
