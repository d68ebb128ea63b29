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
- -0.0021832905097544427
- 0.021498209321121165
- 0.07955321261545435
bias_std:
- 0.0005542614140112491
- 0.0016259397473822386
- 0.0019673916838729207
how: the euroc training sequences (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium,
  V2_01_easy, V2_03_difficult)
