# Bias estimator v9.6 of the raw gyro on euroc, chosen on its training sequences only; how, and the commands: docs/accuracy.md#the-shipped-estimators
prior:
- -0.002297370786463396
- 0.022120807783496708
- 0.07832375334415025
prior_cov:
- - 2.7841931541811916e-07
  - 2.1952453344131656e-07
  - -9.467427559397735e-08
- - 2.1952453344131656e-07
  - 3.5372462173487777e-06
  - 3.7983665968935332e-06
- - -9.467427559397735e-08
  - 3.7983665968935332e-06
  - 4.747554984125037e-06
online:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 0.0
  velocity_time: 2.0
  acc_noise: 0.05
  acc_bias:
  - 0.0
  - 0.0
  - 0.0
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.00019002440104291235
    - -0.0006503953461953425
    - 0.0013772442869549248
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.002
  prior_std: 0.03
  prior_std_no_rest: 0.001
  prior_weight: 1.0
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.00019002440104291235
    - -0.0006503953461953425
    - 0.0013772442869549248
smoother:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 2.0
  velocity_time: 3.0
  acc_noise: 0.05
  acc_bias:
  - 0.0
  - 0.0
  - 0.0
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.00019002440104291235
    - -0.0006503953461953425
    - 0.0013772442869549248
attitude:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 2.0
  velocity_time: 3.0
  acc_noise: 0.05
  acc_bias:
  - -0.01871192112820082
  - 0.11637623745016784
  - 0.06707490948693474
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0001900244010946689
    - -0.000650395346192675
    - 0.0013772442870696362
attitude_bag:
- block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 2.0
  velocity_time: 3.0
  acc_noise: 0.05
  acc_bias:
  - -0.017556228302657136
  - 0.11221306198486056
  - 0.06537923740204754
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0002350993755492036
    - -0.0007487608084114298
    - 0.0013764357567246505
- block: 100
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 0.0
  velocity_time: 2.0
  acc_noise: 0.05
  acc_bias:
  - -0.01799131774457755
  - 0.11453239472796835
  - 0.06929609514630433
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.00012389658858936932
    - -0.0006447327682601132
    - 0.0014708891507364708
- block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 2.0
  velocity_time: 3.0
  acc_noise: 0.05
  acc_bias:
  - -0.018514379113193733
  - 0.11461326876494671
  - 0.06817477330246076
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.00026196847600278445
    - -0.0006441358872858697
    - 0.0014812260474024702
- block: 100
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 1.0
  acc_noise: 0.05
  acc_bias:
  - -0.01998352391625927
  - 0.11880192977236018
  - 0.06195548182872783
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.00021290831376790759
    - -0.0006645690221840472
    - 0.0011320394097970893
- block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 0.0
  velocity_time: 2.0
  acc_noise: 0.05
  acc_bias:
  - -0.018572630431861782
  - 0.11524627330964476
  - 0.06480350381881379
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0001586926659322651
    - -0.0005276821073226156
    - 0.0015114830928343148
- block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 2.0
  velocity_time: 2.0
  acc_noise: 0.05
  acc_bias:
  - -0.01965344726065547
  - 0.12285049614122648
  - 0.07284036542325423
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0001790899972318803
    - -0.0006773717565861849
    - 0.0011868453580173078
steer: attitude
