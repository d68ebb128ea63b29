# Bias estimator for the out-of-fold outputs of runs/euroc-beyond-fold0of3-seed0, runs/euroc-beyond-fold1of3-seed0, runs/euroc-beyond-fold2of3-seed0 on euroc, chosen on the training sequences only (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium, V2_01_easy, V2_03_difficult),
# each scored with the prior of the others, by `python -m experiments.tune_bias --dataset euroc --start lgc_jax/configs/bias_euroc.yaml --forms online smoother --rest-offset --cross-fitted runs/euroc-beyond-fold0of3-seed0 runs/euroc-beyond-fold1of3-seed0 runs/euroc-beyond-fold2of3-seed0`; the search: reports/euroc-beyond-crossfit/seed0-estimator-search.md.
prior:
- -0.002014474632657089
- 0.021953935391830364
- 0.07903190894360464
prior_cov:
- - 2.1795332545764328e-07
  - 6.423133829752909e-07
  - -1.870651763419766e-08
- - 6.423133829752909e-07
  - 9.438287804709603e-06
  - 3.503545793043799e-06
- - -1.870651763419766e-08
  - 3.503545793043799e-06
  - 3.4355808999835874e-06
online:
  block: 50
  gyro_noise: 0.0002
  bias_walk: 2.0e-05
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.01
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 2.0
  velocity_time: 0.1
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0002914414373893785
    - -0.0008176404844768016
    - 0.0007791744905603059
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
  block: 10
  gyro_noise: 0.0002
  bias_walk: 2.0e-05
  prior_std: 0.0001
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.005
  velocity_std: 1.0
  velocity_time: 0.3
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.02
    offset:
    - 0.0004335917859376579
    - -0.0009716602839997841
    - 0.0009433409003781155
