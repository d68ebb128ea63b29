# IMU identity of euroc: `python -m experiments.imu_identity --dataset euroc`
name: euroc
rate_hz: 200.00495922941204
gyro_noise:
- 0.0001781475198560325
- 0.0010447219253136685
acc_noise:
- 0.0021167098066113468
- 0.016630411038159713
bias:
- -0.0021675592774932735
- 0.021769631281060475
- 0.07988155557451149
bias_std:
- 0.0006181837156653153
- 0.0016589382071424642
- 0.0020074160770745778
how: the euroc training sequences (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium,
  V2_01_easy, V2_03_difficult)
