# Bias estimator v7 for the raw gyro on euroc, chosen on the training sequences only (MH_01_easy, MH_03_medium,
# MH_05_difficult, V1_02_medium, V2_01_easy, V2_03_difficult), each scored with the prior and rest offset of the others.
# The prior, offline and smoother: v6 (reports/bias/euroc-v6.yaml). The online filter: searched (1 sweep) from v6's with
# its rest offset measured (`python -m experiments.tune_bias --dataset euroc --forms online --rest-offset --sweeps 1
# --start reports/bias/euroc-v6.yaml`; reports/bias/euroc.md): held out 1.682 against v6's 1.832. The same for the
# smoother gave 1.018 against v6's 1.012 (reports/bias/euroc-v7-smoother-not-adopted.md), and the offline fit with v6's
# settings and an offset 1.844 against 1.372: neither adopted, their offsets stay zero.
prior:
- -0.0022973707864116393
- 0.022120807783499372
- 0.07832375334426496
prior_cov:
- - 2.784193154797596e-07
  - 2.1952453357888347e-07
  - -9.4674275415225e-08
- - 2.1952453357888347e-07
  - 3.537246217363216e-06
  - 3.7983665971985087e-06
- - -9.4674275415225e-08
  - 3.7983665971985087e-06
  - 4.747554984610308e-06
online:
  block: 25
  gyro_noise: 0.0005
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.3
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0003105906408314703
    - -0.0007767748285369072
    - 0.0012813042242146092
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.005
  prior_std: 0.01
  prior_weight: 1.0
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.6
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 0.0
    - 0.0
    - 0.0
smoother:
  block: 100
  gyro_noise: 0.0002
  bias_walk: 2.0e-05
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 1.0
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 0.0
    - 0.0
    - 0.0
