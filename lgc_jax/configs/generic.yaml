# Generic estimator settings, chosen on the EuRoC and TUM-VI training sequences together: `python -m experiments.generic --ship` (reports/generic/results.md)
block_s: 0.5
window_s: 10.0
tilt_s: 1.0
prior_std: 0.005
bias_walk: 0.0001
gyro_noise: 0.002
rest_factor: 4.0
rest_gyro_std: 0.01
rest_acc_std: 0.3
bias_range: 0.2
gravity_std: 0.1
gravity_gate: 0.3
velocity_std: 2.0
velocity_time: 3.0
offline_gravity_std: 0.1
offline_prior_std: 0.02
steer: attitude
wide_std: 0.2
handover_odds: 5.0
motion_noise: 2.0
# Chosen on the same training sequences at 100, 120, 200, 300 and 400 Hz (reports/generic/rest-gate.txt): 3, 5
# and 8 sigmas score alike there (5 kept, a common gate); 0.005 and 0.01 rad/s alike (the looser kept)
rest_gate: 5.0
offline_rest_agree: 0.01
