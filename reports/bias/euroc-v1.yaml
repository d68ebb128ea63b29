# Bias estimator for the raw gyro on euroc, chosen on the training sequences only (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium, V2_01_easy, V2_03_difficult)
# by `python -m experiments.tune_bias --dataset euroc`; the search: reports/bias/euroc-v1.md.
prior:
- -0.0022973707864116393
- 0.022120807783499372
- 0.07832375334426496
online:
  block: 100
  gyro_noise: 0.0005
  bias_walk: 0.0001
  prior_std: 0.002
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.002
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.005
  prior_std: 0.01
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.6
    acc_norm: 0.1
    bias_range: 0.005
