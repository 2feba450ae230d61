# hero explore: IMUs fail at cruise in the mine_entrance adit. The vehicle carries three IMUs, as
# real ones do: two on the companion computer that HeRO reads and votes over (hero_a, which the VIO
# integrates, and hero_b, which the LIO integrates), and the autopilot's own (fcu), on which the
# autopilot runs its own attitude estimator and attitude loop.
#
# At 25 s hero_a dies for good: HeRO integrates hero_b instead (its biases carried over from the
# pair's measured difference), the VIO fails with its IMU and HeRO follows the LIO; exploration goes
# on. At 45 s hero_b drops out too, for 20 s: HeRO has no IMU left, its attitude is Bad, the tree
# lands open loop — and the autopilot, still level on its own IMU, brings the vehicle down from
# cruise at the attitude landing's descent speed. When hero_b is back the LIO re-initialises; the
# position frame broke (nothing tracked the motion for 20 s), so the map and home are dropped, the
# mission explores on from where it landed and ends landed away from home: FAILURE, no crash.
# Format: docs/hero_explore.md.
name: mine_entrance_imu_outage
world: ../worlds/mine_entrance.yaml
tree: ../../trees/mine_exploration.xml
seed: 1
start: {x_m: 60.0, y_m: 2.5, yaw_deg: 0}
max_duration_s: 300
exploration: {max_duration_s: 120, home_reserve_s: 20, cruise_speed_m_s: 0.7}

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
streams:
  - {name: vio, rank: 0, nominal_rate_hz: 20, provides: [position, attitude, velocity, angular_rate]}
  - {name: lio, rank: 1, nominal_rate_hz: 10, provides: [position, attitude, velocity, angular_rate]}
  - {name: flow, rank: 2, nominal_rate_hz: 20, provides: [velocity, height, vertical_velocity]}
emulated_streams:
  - {name: vio, kind: vio, imu: hero_a}
  - {name: lio, kind: lio, imu: hero_b}
  - {name: flow, kind: flow, reinit: {auto: true}}

environment:
  sensor_faults:
    - {sensor: imu, imu: hero_a, start_s: 25, rate_factor: 0}                  # for good
    - {sensor: imu, imu: hero_b, start_s: 45, duration_s: 20, rate_factor: 0}
