<?xml version="1.0"?>
<!-- The default mission: explore a mine with the best mobility service HeRO's quality vector
     allows, fall back when position is lost, land after a few seconds without Global, recover
     and resume exploring (the seed paper's behaviour). docs/mine_exploration_tree.md walks
     through it; trees/tests/mine_exploration.yaml tests every fail-safe transition tick by tick.

     Tunable values are the Parameters script at the top of the mission. -->
<root BTCPP_format="4" main_tree_to_execute="MineExploration">

  <BehaviorTree ID="MineExploration">
    <Sequence name="Mission">
      <Script name="Parameters"
              code="land_after_msec := 3000; reentry_hold_msec := 1000; takeoff_hold_msec := 5000; quality_timeout_msec := 300000; settle_msec := 10000; landed_timeout_msec := 30000; max_recoveries := 3; takeoff_height_m := 1.5; wall_speed_m_s := 0.5; home_attempts := 3; home_retry_msec := 2000; recoveries := 0; must_land := false; mission_done := false; exploration_failed := false; home_failed := false"/>
      <Fallback name="FlyOrStop">
        <!-- One sortie per cycle: it succeeds after a recovery (fly again) and fails when the
             mission is over (done, or landed for good). -->
        <Repeat name="Sorties" num_cycles="-1">
          <Sequence name="Sortie">
            <SubTree ID="Launch" _autoremap="true"/>
            <SubTree ID="Flight" _autoremap="true"/>
            <ScriptCondition name="MissionNotDone" code="!mission_done"/>
            <SubTree ID="Recover" _autoremap="true"/>
          </Sequence>
        </Repeat>
        <!-- SUCCESS means explored, home and landed: a mission that could not get home fails. -->
        <ScriptCondition name="MissionDone" code="mission_done &amp;&amp; !home_failed"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>

  <!-- On the floor: take off once Global quality has held; fail (landed for good) when it does
       not come within quality_timeout_msec. Losing Global during the climb hands over to the
       fail-safes of Flight. -->
  <BehaviorTree ID="Launch">
    <Sequence name="LaunchSteps">
      <WaitForQuality name="WaitForGlobal" service="Global" hold_msec="{takeoff_hold_msec}"
                      timeout_msec="{quality_timeout_msec}"/>
      <Fallback name="TakeoffOrFailSafe">
        <ReactiveSequence name="TakeoffWhileGlobal">
          <ServiceAvailable name="GlobalForTakeoff" service="Global"/>
          <Takeoff height_m="{takeoff_height_m}"/>
        </ReactiveSequence>
        <ScriptCondition name="GlobalLostInClimb" code="!service_global"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>

  <!-- In the air, re-chosen every tick; SUCCESS once a landing has touched down. -->
  <BehaviorTree ID="Flight">
    <ReactiveFallback name="Services">
      <!-- The IMU is bad: nothing closed loop is left. -->
      <ReactiveSequence name="OpenLoopBranch">
        <Inverter name="ImuBad">
          <QualityGood name="AttitudeGood" field="att"/>
        </Inverter>
        <Script name="CommitOpenLoop" code="must_land = true"/>
        <OpenLoopLand/>
      </ReactiveSequence>
      <!-- Global, re-entered only after reentry_hold_msec of unbroken Global quality, so a field
           flapping at its threshold cannot make the services oscillate. -->
      <ReactiveSequence name="GlobalBranch" _failureIf="must_land">
        <ServiceAvailable name="GlobalHeld" service="Global" hold_msec="{reentry_hold_msec}"/>
        <SubTree ID="Explore" _autoremap="true"/>
      </ReactiveSequence>
      <!-- Without Global: dead reckoning on the best local service for land_after_msec at most,
           counted from leaving Global. -->
      <Timeout name="DeadReckoning" msec="{land_after_msec}" _failureIf="must_land">
        <ReactiveFallback name="Degraded">
          <!-- Local is better than ZHold: taken over ZHold only once it has held, but at once
               when ZHold is not there either. -->
          <ReactiveSequence name="LocalBranch">
            <ServiceAvailable name="LocalAvailable" service="Local"/>
            <Fallback name="LocalHeldOrOnlyChoice">
              <ServiceAvailable name="LocalHeld" service="Local" hold_msec="{reentry_hold_msec}"/>
              <Inverter name="NoZHold">
                <ServiceAvailable name="ZHoldThere" service="ZHold"/>
              </Inverter>
            </Fallback>
            <Sequence name="LocalSteps">
              <RequestReinit name="ReinitInLocal" streams="failed"/>
              <Fallback name="WallFollowOrHover">
                <WallFollow speed_m_s="{wall_speed_m_s}"/>
                <Hover/>
              </Fallback>
            </Sequence>
          </ReactiveSequence>
          <ReactiveSequence name="ZHoldBranch">
            <ServiceAvailable name="ZHoldAvailable" service="ZHold"/>
            <Sequence name="ZHoldSteps">
              <RequestReinit name="ReinitInZHold" streams="failed"/>
              <AltitudeHold/>
            </Sequence>
          </ReactiveSequence>
        </ReactiveFallback>
      </Timeout>
      <!-- Attitude only, or the dead-reckoning window is over: land, and stay committed to it
           (must_land) until the floor. -->
      <ReactiveSequence name="LandingBranch">
        <Script name="CommitLanding" code="must_land = true"/>
        <AttitudeLand/>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>

  <!-- Explore until nothing is left, go home, land there. The map and frontiers survive
       landings, so a resumed sortie continues where the last one stopped. A failed flight home
       is tried again home_attempts times, home_retry_msec apart (holding where it is); then the
       vehicle lands where it is, and the mission is reported failed (home_failed). -->
  <BehaviorTree ID="Explore">
    <Sequence name="ExploreThenHome">
      <Fallback name="ExploreUntilDone">
        <ExplorationDone/>
        <ExploreGlobal/>
        <Script name="NoFrontierReachable" code="exploration_failed = true"/>
      </Fallback>
      <Fallback name="HomeOrHere">
        <RetryUntilSuccessful name="HomeAttempts" num_attempts="{home_attempts}">
          <Fallback name="HomeOrWait">
            <ReturnHome/>
            <ForceFailure name="HomeFailed">
              <Sleep name="BeforeNextHomeAttempt" msec="{home_retry_msec}"/>
            </ForceFailure>
          </Fallback>
        </RetryUntilSuccessful>
        <Script name="HomeNotReached" code="home_failed = true"/>
      </Fallback>
      <Script name="MissionComplete" code="mission_done = true"/>
      <Fallback name="LandHomeOrHere">
        <Sequence name="AtHome">
          <ScriptCondition name="HomeReached" code="!home_failed"/>
          <AttitudeLand name="LandAtHome"/>
        </Sequence>
        <AttitudeLand name="LandAwayFromHome"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>

  <!-- On the floor after a fail-safe landing: spend one recovery attempt, ask the streams to
       re-initialise, let the dust settle. Fails (landed for good) when the attempts are spent. -->
  <BehaviorTree ID="Recover">
    <Sequence name="RecoverSteps">
      <WaitLanded timeout_msec="{landed_timeout_msec}"/>
      <ReinitAttemptsLeft used="{recoveries}" max="{max_recoveries}"/>
      <RequestReinit name="ReinitAfterLanding" streams="failed" count="{recoveries}"/>
      <Script name="ClearLanding" code="must_land = false"/>
      <Sleep name="LetDustSettle" msec="{settle_msec}"/>
    </Sequence>
  </BehaviorTree>

</root>
