# Tick-level scenarios of trees/mine_exploration.xml: launch, the dead-reckoning window, landing,
# recovery and resume, retries running out, IMU failure at any point, flapping quality, and the
# end of the mission. The actions are the real nodes, run against the scripted services of
# hero-tree (svc_* entries, docs/bt_testing.md); time moves only with advance_ms.
# Every row entered from every other row: mine_exploration_rows.yaml.
# Run: build/bin/hero-tree test trees/tests/mine_exploration.yaml
tree: ../mine_exploration.xml
scenarios:
  - name: on the floor it waits for Global to hold 5 s, then takes off and explores
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - expect: {running_only: [WaitForGlobal], blackboard: {svc_lander_command: ''}}
      - advance_ms: 4999
      - tick
      - expect: {running_only: [WaitForGlobal]}
      - advance_ms: 1
      - tick
      - expect: {running_only: [Takeoff], blackboard: {svc_lander_command: takeoff}}
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - expect: {running_only: [ExploreGlobal], blackboard: {svc_global_command: explore}}

  - name: without Global quality on the floor it never takes off and gives up after the timeout
    steps:
      - set: {quality_p: false, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 299999
      - tick
      - expect: {running_only: [WaitForGlobal], blackboard: {svc_lander_command: ''}}
      - advance_ms: 1
      - tick
      - expect: {root: FAILURE, blackboard: {svc_lander_command: ''}}

  - name: position lost and back within the 3 s window - wall following, one re-init request, then exploring again
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - expect: {running_only: [ExploreGlobal]}
      - set: {quality_p: false}
      - tick
      - expect: {running_only: [WallFollow], blackboard: {svc_global_command: '', svc_local_command: wall_follow, svc_reinit_requests: 1}}
      - advance_ms: 1000
      - tick
      - set: {quality_p: true}
      - tick
      - expect: {running_only: [WallFollow]}
      - advance_ms: 999
      - tick
      - expect: {running_only: [WallFollow]}
      - advance_ms: 1
      - tick
      - expect: {running_only: [ExploreGlobal], blackboard: {svc_local_command: '', svc_reinit_requests: 1}}

  - name: position lost beyond the window lands on attitude, and stays landing when Global returns
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_p: false}
      - tick
      - advance_ms: 2999
      - tick
      - expect: {running_only: [WallFollow]}
      - advance_ms: 1
      - tick
      - expect: {running_only: [AttitudeLand], blackboard: {svc_lander_command: attitude_land, svc_local_command: '', must_land: true}}
      - set: {quality_p: true}
      - advance_ms: 2000
      - tick: 3
      - expect: {running_only: [AttitudeLand]}

  - name: the window counts from leaving Global, across Local and ZHold
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_p: false}
      - tick
      - advance_ms: 1500
      - set: {quality_vxy: false}
      - tick
      - expect: {running_only: [AltitudeHold], blackboard: {svc_local_command: altitude_hold, svc_reinit_requests: 2}}
      - advance_ms: 1499
      - tick
      - expect: {running_only: [AltitudeHold]}
      - advance_ms: 1
      - tick
      - expect: {running_only: [AttitudeLand]}

  - name: after a fail-safe landing it re-initialises, waits for the dust and for Global to hold, then resumes exploring
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {svc_takeoff: running}
      - set: {quality_p: false, quality_gpz: false, quality_vxy: false, quality_vz: false}
      - tick
      - expect: {running_only: [AttitudeLand]}
      - set: {svc_landed: true, svc_failed_streams: 2}
      - tick
      - expect: {running_only: [LetDustSettle], blackboard: {recoveries: 1, svc_reinit_requests: 1, svc_reinit_streams: 2, must_land: false, svc_lander_command: attitude_land}}
      - advance_ms: 9999
      - tick
      - expect: {running_only: [LetDustSettle]}
      - advance_ms: 1
      - tick
      - expect: {status: {LetDustSettle: SUCCESS, Sortie: SUCCESS}}
      - tick
      - expect: {running_only: [WaitForGlobal]}
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true}
      - tick
      - advance_ms: 4999
      - tick
      - expect: {running_only: [WaitForGlobal]}
      - advance_ms: 1
      - tick
      - expect: {running_only: [Takeoff], blackboard: {svc_lander_command: takeoff}}
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - expect: {running_only: [ExploreGlobal], blackboard: {svc_global_command: explore, recoveries: 1}}

  - name: repeated failures spend the three recoveries, then it stays on the floor for good
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true, svc_takeoff: success}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_landed: false}
      - tick
      - expect: {running_only: [ExploreGlobal]}
      # failure 1
      - set: {quality_p: false, quality_gpz: false, quality_vxy: false, quality_vz: false}
      - tick
      - set: {svc_landed: true}
      - tick
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true}
      - advance_ms: 10000
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_landed: false}
      - tick
      - expect: {running_only: [ExploreGlobal], blackboard: {recoveries: 1}}
      # failure 2
      - set: {quality_p: false, quality_gpz: false, quality_vxy: false, quality_vz: false}
      - tick
      - set: {svc_landed: true}
      - tick
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true}
      - advance_ms: 10000
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_landed: false}
      - tick
      - expect: {running_only: [ExploreGlobal], blackboard: {recoveries: 2}}
      # failure 3
      - set: {quality_p: false, quality_gpz: false, quality_vxy: false, quality_vz: false}
      - tick
      - set: {svc_landed: true}
      - tick
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true}
      - advance_ms: 10000
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_landed: false}
      - tick
      - expect: {running_only: [ExploreGlobal], blackboard: {recoveries: 3, svc_reinit_requests: 3}}
      # failure 4: no attempt left
      - set: {quality_p: false, quality_gpz: false, quality_vxy: false, quality_vz: false}
      - tick
      - expect: {running_only: [AttitudeLand]}
      - set: {svc_landed: true}
      - tick
      - expect: {root: FAILURE, status: {ReinitAttemptsLeft: FAILURE}, blackboard: {recoveries: 3, svc_reinit_requests: 3}}

  - name: IMU failure on the floor keeps it on the floor
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: false, svc_landed: true}
      - tick
      - advance_ms: 10000
      - tick
      - expect: {running_only: [WaitForGlobal], blackboard: {svc_lander_command: ''}}

  - name: IMU failure during the climb lands open loop
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - expect: {running_only: [Takeoff]}
      - set: {quality_att: false, svc_landed: false}
      - tick
      - expect: {running_only: [OpenLoopLand], blackboard: {svc_lander_command: open_loop_land}}

  - name: IMU failure while exploring lands open loop
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_att: false}
      - tick
      - expect: {running_only: [OpenLoopLand], blackboard: {svc_global_command: ''}}
      - set: {svc_landed: true}
      - tick
      - expect: {running_only: [LetDustSettle], blackboard: {recoveries: 1}}

  - name: IMU failure while wall following lands open loop
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_p: false}
      - tick
      - expect: {running_only: [WallFollow]}
      - set: {quality_att: false}
      - tick
      - expect: {running_only: [OpenLoopLand], blackboard: {svc_local_command: ''}}

  - name: IMU failure during an attitude landing switches to open loop, and back when the IMU returns
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_p: false, quality_gpz: false, quality_vxy: false, quality_vz: false}
      - tick
      - expect: {running_only: [AttitudeLand]}
      - set: {quality_att: false}
      - tick
      - expect: {running_only: [OpenLoopLand]}
      - set: {quality_att: true}
      - tick
      - expect: {running_only: [AttitudeLand]}

  - name: a position flapping at its threshold leaves Global once and does not come back until it holds
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_p: false}
      - tick
      - advance_ms: 200
      - set: {quality_p: true}
      - tick
      - advance_ms: 200
      - set: {quality_p: false}
      - tick
      - advance_ms: 200
      - set: {quality_p: true}
      - tick
      - advance_ms: 200
      - set: {quality_p: false}
      - tick
      - advance_ms: 200
      - set: {quality_p: true}
      - tick
      - advance_ms: 200
      - set: {quality_p: false}
      - tick
      - expect: {running_only: [WallFollow], blackboard: {svc_reinit_requests: 1, svc_global_command: ''}}
      - advance_ms: 1800
      - tick
      - expect: {running_only: [AttitudeLand]}

  - name: a horizontal velocity flapping in Local goes to ZHold once and stays there until Local holds
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_p: false}
      - tick
      - expect: {running_only: [WallFollow]}
      - set: {quality_vxy: false}
      - tick
      - expect: {running_only: [AltitudeHold]}
      - advance_ms: 100
      - set: {quality_vxy: true}
      - tick
      - expect: {running_only: [AltitudeHold]}
      - advance_ms: 100
      - set: {quality_vxy: false}
      - tick
      - advance_ms: 100
      - set: {quality_vxy: true}
      - tick
      - expect: {running_only: [AltitudeHold], blackboard: {svc_reinit_requests: 2}}
      - advance_ms: 1000
      - tick
      - expect: {running_only: [WallFollow], blackboard: {svc_reinit_requests: 3}}

  - name: a dead end makes wall following fail over to hovering
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {quality_p: false}
      - tick
      - set: {svc_wall_follow: failure}
      - tick
      - expect: {running_only: [Hover], blackboard: {svc_local_command: hover}}

  - name: Global lost during the climb hands over to wall following
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - expect: {running_only: [Takeoff]}
      - set: {quality_p: false, svc_landed: false}
      - tick
      - expect: {running_only: [WallFollow], blackboard: {svc_lander_command: ''}}

  - name: exploration done - it returns home, lands there and the mission succeeds
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {svc_explore: success, svc_exploration_done: true}
      - tick
      - expect: {running_only: [ReturnHome], blackboard: {svc_global_command: return_home}}
      - set: {svc_return_home: success}
      - tick
      - expect: {running_only: [LandAtHome], blackboard: {mission_done: true}}
      - set: {svc_landed: true}
      - tick
      - expect: {root: SUCCESS, blackboard: {recoveries: 0}}

  - name: home cannot be reached - tried three times 2 s apart, then it lands where it is and the mission fails
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {svc_explore: success, svc_exploration_done: true}
      - tick
      - expect: {running_only: [ReturnHome]}
      - set: {svc_return_home: failure}
      - tick
      - expect: {running_only: [BeforeNextHomeAttempt], blackboard: {home_failed: false}}
      - advance_ms: 2000
      - tick
      - expect: {running_only: [BeforeNextHomeAttempt]}
      - advance_ms: 2000
      - tick
      - expect: {running_only: [BeforeNextHomeAttempt]}
      - advance_ms: 2000
      - tick
      - expect: {running_only: [LandAwayFromHome], blackboard: {home_failed: true, mission_done: true}}
      - set: {svc_landed: true}
      - tick
      - expect: {root: FAILURE}

  - name: home reached on the second attempt - it lands at home and the mission succeeds
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {svc_explore: success, svc_exploration_done: true}
      - tick
      - set: {svc_return_home: failure}
      - tick
      - expect: {running_only: [BeforeNextHomeAttempt]}
      - set: {svc_return_home: running}
      - advance_ms: 2000
      - tick
      - expect: {running_only: [ReturnHome]}
      - set: {svc_return_home: success}
      - tick
      - expect: {running_only: [LandAtHome], blackboard: {home_failed: false}}
      - set: {svc_landed: true}
      - tick
      - expect: {root: SUCCESS}

  - name: no reachable frontier - it goes home and ends the mission
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {svc_explore: failure}
      - tick
      - expect: {running_only: [ReturnHome], blackboard: {exploration_failed: true}}

  - name: a recovery after exploration is done goes straight home
    steps:
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true, quality_att: true, svc_landed: true}
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_takeoff: success, svc_landed: false}
      - tick
      - set: {svc_explore: success, svc_exploration_done: true}
      - tick
      - expect: {running_only: [ReturnHome]}
      - set: {quality_p: false, quality_gpz: false, quality_vxy: false, quality_vz: false}
      - tick
      - set: {svc_landed: true}
      - tick
      - set: {quality_p: true, quality_gpz: true, quality_vxy: true, quality_vz: true}
      - advance_ms: 10000
      - tick
      - advance_ms: 5000
      - tick
      - set: {svc_landed: false}
      - tick
      - expect: {running_only: [ReturnHome], blackboard: {svc_global_command: return_home, recoveries: 1}}
