# hero campaign: the base mission of missions/campaigns/deep_mine_compound.yaml. The calm deep_mine
# exploration from the adit 20 m before the level-1 hub (budget 150 s, home reserve 20 s, 0.7 m/s)
# on the campaign's vehicle: LIO (rank 0, on IMU hero_b), VIO (rank 1, on hero_a), flow + range
# finder (rank 2, seeing the floor through dense haze), two companion IMUs HeRO votes over and the
# autopilot's own (fcu). No fault of its own: the campaign merges the faults it draws per seed into
# `environment:`. Also flies as it is. Formats: docs/hero_explore.md, docs/hero_campaign.md.
name: deep_mine_campaign
world: ../worlds/deep_mine.yaml
tree: ../../trees/mine_exploration.xml
seed: 1
start: {x_m: 60.0, y_m: 1.0, yaw_deg: 0}
max_duration_s: 500
exploration: {max_duration_s: 150, home_reserve_s: 20, cruise_speed_m_s: 0.7}

imus:
  - {name: hero_a, gyro_bias_rad_s: [0.004, -0.003, 0.002], accel_bias_m_s2: [0.08, -0.05, 0.10]}
  - {name: hero_b, gyro_bias_rad_s: [-0.003, 0.002, -0.004], accel_bias_m_s2: [-0.06, 0.07, -0.08]}
  - {name: fcu, gyro_bias_rad_s: [0.002, 0.003, -0.002], accel_bias_m_s2: [0.05, 0.04, -0.06]}
autopilot: {imu: fcu}

resiliency:
  selection: ranked
  imu: {nominal_rate_hz: 200, sources: [hero_a, hero_b]}
  imu_rate_output: true
stream_defaults:
  rate: {min_fraction: 0.5, window_s: 1.0, gap_periods: 3.0, recover_hold_s: 1.0}
  jump: {max_speed_m_s: 4.0, position_margin_m: 0.1, max_angular_rate_rad_s: 3.0, attitude_margin_rad: 0.1}
  reinit: {max_attempts: 6, backoff_s: 1.0, backoff_factor: 1.5, timeout_s: 20.0, probation_s: 2.0}
# LIO first: in a mine the LiDAR is the metric sensor — no scale to lose, dust up to 0.5 costs it
# nothing (the camera is blind from 0.5), darkness and bare shotcrete none — while a VIO's scale
# error (1 % per initialisation here) and its drift on a featureless stretch add up over a flight:
# ranked first it held a Good position 1.46 m off in a 35-seed campaign on mine_entrance (seed 18).
streams:
  - {name: lio, rank: 0, nominal_rate_hz: 10, provides: [position, attitude, velocity, angular_rate]}
  - {name: vio, rank: 1, nominal_rate_hz: 20, provides: [position, attitude, velocity, angular_rate]}
  - {name: flow, rank: 2, nominal_rate_hz: 20, provides: [velocity, height, vertical_velocity]}
emulated_streams:
  - {name: vio, kind: vio, imu: hero_a}
  - {name: lio, kind: lio, imu: hero_b}
  # The flow camera looks at the floor 1.5 m below through its own light: haze that blinds the
  # forward camera and ends the LiDAR's returns leaves it enough contrast (as in
  # mine_entrance_dense_dust).
  - {name: flow, kind: flow, failure: {dust_clear: 0.97, dust_opaque: 1.0}, reinit: {auto: true}}
