# hero explore: the lamps fail mine-wide for 40 s while the vehicle explores the mine_entrance adit.
# Both cameras go blind: the VIO (the only position source) and the optical flow (the only velocity
# source) fail together, and only the IMU is left: HeRO reports attitude only, the mission tree lands
# on attitude at once, and on the floor (motors stopped) the estimate stays where it landed instead
# of dead reckoning away. When the light returns it spends one recovery, waits for Global, takes off,
# resumes on the map it kept (or starts a new one when the frame broke), flies home and lands there.
# Format: docs/hero_explore.md.
name: mine_entrance_darkness
world: ../worlds/mine_entrance.yaml
tree: ../../trees/mine_exploration.xml
seed: 2
start: {x_m: 60.0, y_m: 2.5, yaw_deg: 0}
max_duration_s: 400
exploration: {max_duration_s: 90, home_reserve_s: 20, cruise_speed_m_s: 0.7}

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
  - {name: flow, rank: 1, nominal_rate_hz: 20, provides: [velocity, height, vertical_velocity]}
emulated_streams:
  - {name: vio, kind: vio}
  # The flow camera looks at the floor 1.5 m below through its own light: the haze that blinds the
  # forward stereo camera leaves it enough contrast.
  - {name: flow, kind: flow, failure: {dust_clear: 0.6, dust_opaque: 1.0}, reinit: {auto: true}}

environment:
  darkness:
    - name: lamps_out          # no region: everywhere
      start_s: 30
      duration_s: 40
      light_scale: 0.0
