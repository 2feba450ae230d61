# hero fly: the Local service down mine_entrance's adit: rough walls (0.15 m), a declining floor,
# a 4.6-degree bend at x = 120 and the alcove on the left at x = 180. Wall following centred at
# 1.5 m/s for 150 m (by the estimated velocity), holding 1.5 m above the floor on the flow
# stream's height (without it the vehicle would keep its altitude while the tunnel descends, and
# stop at the ceiling). Format: docs/hero_fly.md.
name: adit_wall_follow
world: ../worlds/mine_entrance.yaml
seed: 1
start: {x_m: 40.0, y_m: 1.667, yaw_deg: 2.4}
max_duration_s: 200

resiliency:
  selection: ranked
  imu: {nominal_rate_hz: 200}
  imu_rate_output: true
streams:
  - {name: vio, rank: 0, nominal_rate_hz: 20, provides: [position, attitude, velocity]}
  - {name: lio, rank: 1, nominal_rate_hz: 10, provides: [position, attitude, velocity]}
  - {name: flow, rank: 2, nominal_rate_hz: 20, provides: [velocity, height, vertical_velocity]}
emulated_streams:
  - {name: vio, kind: vio}
  - {name: lio, kind: lio}
  - {name: flow, kind: flow}

setpoints:
  - {type: takeoff, height_m: 1.5, timeout_s: 10}
  - {type: wall_follow, mode: centre, speed_m_s: 1.5, distance_m: 150, height_m: 1.5, timeout_s: 180}
  - {type: local_hover, duration_s: 3}
  - {type: attitude_land, timeout_s: 20}
