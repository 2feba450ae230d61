# hero explore: explore deep_mine (three levels, a ring, a ramp, a shaft) in clean air with the
# default mission tree, from the adit 60 m inside the portal, 20 m before the level-1 hub (nearer
# the portal, the open ground outside draws the frontiers). The vehicle takes off once Global
# quality has held, explores frontiers for 300 s (the budget counts the flight home), flies home
# and lands there: the tree should end in SUCCESS. Streams as in mine_entrance_calm.
# Format: docs/hero_explore.md.
name: deep_mine_calm
world: ../worlds/deep_mine.yaml
tree: ../../trees/mine_exploration.xml
seed: 1
start: {x_m: 60.0, y_m: 1.0, yaw_deg: 0}
max_duration_s: 600
exploration: {max_duration_s: 300, home_reserve_s: 20, cruise_speed_m_s: 0.7}

resiliency:
  selection: ranked
  imu: {nominal_rate_hz: 200}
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
  - {name: vio, kind: vio}
  - {name: lio, kind: lio}
  - {name: flow, kind: flow, reinit: {auto: true}}
