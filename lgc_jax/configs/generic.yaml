# Generic estimator settings, chosen on the EuRoC and TUM-VI training sequences together: `python -m experiments.generic --ship` (reports/generic/results.md)
block_s: 0.5
window_s: 10.0
tilt_s: 1.0
prior_std: 0.005
bias_walk: 0.0001
gyro_noise: 0.002
rest_factor: 4.0
rest_gyro_std: 0.01
bias_range: 0.2
gravity_std: 0.1
gravity_gate: 0.3
velocity_std: 2.0
velocity_time: 3.0
offline_gravity_std: 0.1
offline_prior_std: 0.02
steer: attitude
