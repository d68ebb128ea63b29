# Bias estimator for the out-of-fold outputs of runs/euroc-beyond-fold0of3-seed1, runs/euroc-beyond-fold1of3-seed1, runs/euroc-beyond-fold2of3-seed1 on euroc, chosen on the training sequences only (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium, V2_01_easy, V2_03_difficult),
# each scored with the prior of the others, by `python -m experiments.tune_bias --dataset euroc --start lgc_jax/configs/bias_euroc.yaml --forms online smoother --rest-offset --cross-fitted runs/euroc-beyond-fold0of3-seed1 runs/euroc-beyond-fold1of3-seed1 runs/euroc-beyond-fold2of3-seed1`; the search: reports/euroc-beyond-crossfit/seed1-estimator-search.md.
prior:
- -0.0030507223459488877
- 0.022297792362333823
- 0.07761243328966923
prior_cov:
- - 2.364980747423558e-06
  - -1.833242079143754e-06
  - -5.6372686885222036e-06
- - -1.833242079143754e-06
  - 2.2714865772075994e-06
  - 5.120116187336146e-06
- - -5.6372686885222036e-06
  - 5.120116187336146e-06
  - 1.4510162817844044e-05
online:
  block: 200
  gyro_noise: 0.0002
  bias_walk: 2.0e-06
  prior_std: 0.0001
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.01
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 0.5
  velocity_time: 10.0
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0015270598756244845
    - -0.0004047298945660885
    - -0.0010799912523500228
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
  block: 200
  gyro_noise: 0.0002
  bias_walk: 2.0e-05
  prior_std: 0.0001
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.3
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.01
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.003
    offset:
    - 0.0013508305239992714
    - -0.00042295525844852824
    - -0.00070856733468809
