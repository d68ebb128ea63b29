# TUM-VI rooms: the paper's split (SPEC.md section 4); the IMU runs at 199.4 Hz, not 200 (read the timestamps).
# Copy this file beside your own <sequence>.npz files (python -m experiments.download writes them) to use
# them as a dataset folder: lgc-jax dataset check FOLDER; lgc-jax train --dataset FOLDER.
name: tumvi
imu: BMI160 (TUM-VI, OptiTrack ground truth in the rooms)
rate_hz: 199.4
rate_tolerance: 0.02
format: npz
asl:  # the official download's layout (python -m experiments.download --from)
  imu_csv: mav0/imu0/data.csv
  gt_csv: mav0/mocap0/data.csv
sequences:
  room1: {role: train, samples: 28116}
  room2: {role: test, samples: 28722}
  room3: {role: train, samples: 28116}
  room4: {role: test, samples: 22204}
  room5: {role: train, samples: 28375}
  room6: {role: test, samples: 26084}
