# IMU identity of tumvi: `python -m experiments.imu_identity --dataset tumvi`
name: tumvi
rate_hz: 199.36800076052856
gyro_noise: null
acc_noise: null
bias:
- -0.0002027608041687912
- 0.00011208443929988041
- 0.00015192970344183698
bias_std:
- 0.00045822771212572266
- 2.078005968276734e-05
- 0.00015129650975810328
how: the tumvi training sequences (room1, room3, room5)
