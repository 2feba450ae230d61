// The frame checks: a sensor's pose converted to the body, the constant rotation between two
// frames from their angular rates, gravity in a stream's world from the accelerometer, and the
// resiliency logic naming a rotated stream, levelling a tilted world and never letting an
// unlevelled stream feed the output.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <random>
#include <set>

#include "estimation/frames/gravity_direction.hpp"
#include "estimation/frames/imu_trace.hpp"
#include "estimation/frames/rotation_alignment.hpp"
#include "estimation/frames/sensor_to_body.hpp"
#include "estimation/imu/so3.hpp"
#include "estimation/resiliency_logic.hpp"

using namespace hero::estimation;
using hero::fromSeconds;
using hero::TimeUs;
using hero::toSeconds;

namespace {

constexpr double kG = 9.81;
constexpr TimeUs kImuPeriodUs = 5'000;
constexpr TimeUs kOdometryPeriodUs = 50'000;

// A flight that turns about all three axes: a horizontal circle at 1 m/s with heave, the heading
// following the circle, and roll and pitch swinging by 0.3 rad.
StampedPose bodyAt(double t) {
  const Eigen::Vector3d p(3.0 * std::cos(0.33 * t), 3.0 * std::sin(0.33 * t),
                          1.5 + 0.2 * std::sin(0.9 * t));
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(0.33 * t + 1.57, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(0.3 * std::sin(1.7 * t), Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(0.3 * std::sin(2.3 * t + 0.5), Eigen::Vector3d::UnitX());
  return StampedPose{fromSeconds(t), p, q.normalized()};
}

ImuSample imuAt(double t) {
  const double h = 1e-4;
  const StampedPose a = bodyAt(t - h), b = bodyAt(t), c = bodyAt(t + h);
  ImuSample s;
  s.stamp_us = fromSeconds(t);
  s.gyro_rad_s = so3::log(a.q.conjugate() * c.q) / (2.0 * h);
  const Eigen::Vector3d acc = (c.p - 2.0 * b.p + a.p) / (h * h);
  s.accel_m_s2 = b.q.conjugate() * (acc + Eigen::Vector3d(0, 0, kG));
  return s;
}

// EuRoC's cam0 extrinsic, roughly: the camera turned 90 deg about the body z, 7 cm off.
SensorToBody camera() {
  SensorToBody e;
  e.q_body_sensor = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  e.p_body_sensor = Eigen::Vector3d(-0.02, -0.065, 0.01);
  return e;
}

TEST(SensorToBody, TheSensorsPoseVelocityAndRateBecomeTheBodys) {
  const SensorToBody e = camera();
  const StampedPose body = bodyAt(3.0);
  const Eigen::Vector3d omega_b(0.2, -0.4, 0.9), v_b(1.0, 0.5, -0.2);
  OdometrySample s;
  s.fields = kPosition | kAttitude | kBodyVelocity | kAngularRate;
  s.q_world_body = body.q * e.q_body_sensor;             // the sensor's attitude
  s.p_world = body.p + body.q * e.p_body_sensor;         // the sensor's position
  s.omega_body = e.q_body_sensor.conjugate() * omega_b;  // in the sensor frame
  // The sensor's velocity: the body's plus omega x lever arm, in the sensor frame.
  s.v_body = e.q_body_sensor.conjugate() * (v_b + omega_b.cross(e.p_body_sensor));
  expressInBody(e, s);
  EXPECT_LT((s.p_world - body.p).norm(), 1e-12);
  EXPECT_LT(s.q_world_body.angularDistance(body.q), 1e-12);
  EXPECT_LT((s.omega_body - omega_b).norm(), 1e-12);
  EXPECT_LT((s.v_body - v_b).norm(), 1e-12);
}

TEST(SensorToBody, CovariancesFollowTheLeverArm) {
  const SensorToBody e = camera();
  OdometrySample s;
  s.fields = kPosition | kAttitude;
  s.q_world_body = bodyAt(1.0).q * e.q_body_sensor;
  s.has_pose_cov = true;
  s.pose_cov.setZero();
  s.pose_cov.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * 1e-4;  // attitude only
  const Eigen::Quaterniond q_ws = s.q_world_body;
  expressInBody(e, s);
  // The body's position inherits the attitude error through the 7 cm lever arm: sigma ~ 1e-2 x
  // 0.068 m; the attitude error, rotated into the body frame, keeps its size.
  const Eigen::Vector3d p_sb = -(e.q_body_sensor.conjugate() * e.p_body_sensor);
  const Eigen::Matrix3d j = -q_ws.toRotationMatrix() * so3::skew(p_sb);
  EXPECT_LT((s.pose_cov.topLeftCorner<3, 3>() - 1e-4 * j * j.transpose()).norm(), 1e-15);
  const double rotation_trace = s.pose_cov.bottomRightCorner<3, 3>().trace();
  EXPECT_NEAR(rotation_trace, 3e-4, 1e-15);
}

TEST(RotationAlignment, FindsTheRotationBetweenTwoFramesDespiteAGyroBias) {
  const Eigen::Quaterniond r(Eigen::AngleAxisd(1.2, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  const Eigen::Vector3d bias(0.02, -0.08, 0.05);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  RotationAlignment a;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d w_b = imuAt(0.1 * k).gyro_rad_s;
    const Eigen::Vector3d w_a =
        r * w_b + bias + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    a.add(w_a, w_b, 0.5);
  }
  const RotationAlignmentResult s = a.solve(50, 0.1, 0.35);
  ASSERT_TRUE(s.observable);
  EXPECT_LT(s.q_a_b.angularDistance(r), 0.01);
}

TEST(RotationAlignment, TurningAboutOneAxisPinsNothingDown) {
  RotationAlignment a;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d w(0.0, 0.0, 0.5 * std::sin(0.3 * k));
    a.add(w, w, 0.5);
  }
  EXPECT_FALSE(a.solve(50, 0.1, 0.35).observable);
}

TEST(GravityDirection, TheAccelerometerFindsATiltedWorld) {
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(1.92, Eigen::Vector3d::UnitX()));  // 110 deg
  ImuTrace imu(2000, 0.1);
  PoseHistory h(200);
  for (TimeUs t = 0; t <= fromSeconds(3.0); t += kImuPeriodUs) {
    imu.add(imuAt(toSeconds(t)));
    if (t % kOdometryPeriodUs == 0) {
      const StampedPose b = bodyAt(toSeconds(t));
      h.push(HistoryEntry{StampedPose{t, tilt * b.p, tilt * b.q}, Eigen::Matrix3d::Zero(), false});
    }
  }
  const GravityEstimate g = gravityFromImu(h, imu, fromSeconds(1.0), fromSeconds(2.5), 0.2);
  ASSERT_TRUE(g.valid);
  EXPECT_NEAR(g.tilt_rad, 1.92, 0.01);
  EXPECT_NEAR(g.magnitude_m_s2, kG, 0.05);
  EXPECT_LT(g.halves_angle_rad, 0.01);
  // The levelling rotation brings the stream's up back to +z.
  EXPECT_LT(((g.q_level * tilt) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(),
            0.02);
}

// Drives a logic with an IMU and streams that report the flight as configured per stream.
struct Flight {
  struct Publish {
    SensorToBody sensor;  // publish this sensor's pose
    Eigen::Quaterniond q_world = Eigen::Quaterniond::Identity();
  };
  Flight(ResiliencyConfig c, std::vector<Publish> p) : logic(std::move(c)), publish(std::move(p)) {}

  void run(double until_s) {
    for (; t_us <= fromSeconds(until_s); t_us += kImuPeriodUs) {
      logic.addImu(imuAt(toSeconds(t_us)));
      if (t_us % kOdometryPeriodUs == 0) {
        const StampedPose b = bodyAt(toSeconds(t_us));
        for (std::size_t i = 0; i < publish.size(); ++i) {
          OdometrySample s;
          s.stamp_us = t_us;
          s.fields = kPosition | kAttitude;
          const Publish& p = publish[i];
          s.p_world = p.q_world * (b.p + b.q * p.sensor.p_body_sensor);
          s.q_world_body = (p.q_world * b.q * p.sensor.q_body_sensor).normalized();
          logic.addOdometry(static_cast<int>(i), s);
        }
      }
      const HeroState& st = logic.update(t_us);
      for (const auto& e : logic.events()) events.push_back(e);
      logic.clearEvents();
      logic.clearReinitRequests();
      if (st.selected >= 0) ever_selected.insert(st.selected);
      selected = st.selected;
      // Whenever there is an output, it is the body's pose in a gravity-aligned frame.
      if (st.valid && st.selected >= 0) {
        const StampedPose b = bodyAt(toSeconds(st.stamp_us));
        const double up_error = std::acos(std::clamp(
            (st.q_world_body * Eigen::Vector3d::UnitZ()).dot(b.q * Eigen::Vector3d::UnitZ()), -1.0,
            1.0));
        worst_up_error = std::max(worst_up_error, up_error);
      }
    }
  }
  bool hasFrameEvent(const std::string& stream, const std::string& containing) const {
    for (const auto& e : events) {
      if (e.kind == EventKind::Frame && e.stream == stream &&
          e.reason.find(containing) != std::string::npos)
        return true;
    }
    return false;
  }
  int failures() const {
    int n = 0;
    for (const auto& e : events) n += e.kind == EventKind::CheckFailed;
    return n;
  }

  ResiliencyLogic logic;
  std::vector<Publish> publish;
  TimeUs t_us = 0;
  std::vector<ResiliencyEvent> events;
  std::set<int> ever_selected;
  int selected = -1;
  double worst_up_error = 0.0;
};

Flight::Publish cameraPose() {
  Flight::Publish p;
  p.sensor = camera();
  return p;
}

Flight::Publish inWorld(const Eigen::Quaterniond& q_world) {
  Flight::Publish p;
  p.q_world = q_world;
  return p;
}

ResiliencyConfig withImu(const std::vector<std::string>& names) {
  ResiliencyConfig c;
  c.imu.enabled = true;
  for (std::size_t i = 0; i < names.size(); ++i) {
    StreamConfig s;
    s.name = names[i];
    s.rank = static_cast<int>(i);
    c.streams.push_back(s);
  }
  return c;
}

TEST(FrameChecks, ACameraPoseWithoutItsExtrinsicIsNamedAndNeverTheOutput) {
  // The best-ranked stream publishes a camera's pose and declares nothing.
  Flight f(withImu({"cam", "body", "body2"}), {cameraPose(), {}, {}});
  f.run(12.0);
  EXPECT_EQ(f.logic.streamFrame(0).body, BodyFrameCheck::Rotated);
  EXPECT_NEAR(Eigen::AngleAxisd(f.logic.streamFrame(0).q_body_fix).angle(), M_PI / 2, 0.03);
  EXPECT_TRUE(f.hasFrameEvent("cam", "rotated 9"));
  EXPECT_TRUE(f.hasFrameEvent("cam", "about z from the body"));
  EXPECT_TRUE(f.hasFrameEvent("cam", "declare sensor_to_body"));
  EXPECT_EQ(f.logic.streamFrame(1).body, BodyFrameCheck::Verified);
  EXPECT_EQ(f.ever_selected.count(0), 0u) << "a camera's attitude is not the body's";
  EXPECT_EQ(f.selected, 1);
  EXPECT_EQ(f.failures(), 0) << "the rotated frame is named, not voted away";
  EXPECT_LT(f.worst_up_error, 0.01);
}

TEST(FrameChecks, ADeclaredExtrinsicMakesTheCameraStreamTheBody) {
  ResiliencyConfig c = withImu({"cam", "body", "body2"});
  c.streams[0].has_sensor_to_body = true;
  c.streams[0].sensor_to_body = camera();
  Flight f(c, {cameraPose(), {}, {}});
  f.run(12.0);
  EXPECT_EQ(f.logic.streamFrame(0).body, BodyFrameCheck::Verified);
  EXPECT_EQ(f.selected, 0) << "the best-ranked stream, converted, is the output";
  EXPECT_EQ(f.failures(), 0);
  EXPECT_LT(f.worst_up_error, 0.01);
}

TEST(FrameChecks, ATiltedWorldIsLevelledBeforeItMayBeTheOutput) {
  // The best-ranked stream lives in a world tilted 110 deg.
  ResiliencyConfig c = withImu({"tilted", "body"});
  c.streams[0].world = WorldFrame::Tilted;
  // Compared and Healthy within 0.6 s, long before it can be levelled.
  c.consistency.window_s = 0.3;
  for (auto& s : c.streams) s.reinit.probation_s = 0.5;
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(1.92, Eigen::Vector3d::UnitX()));
  Flight f(c, {inWorld(tilt), {}});
  f.run(2.0);
  EXPECT_EQ(f.logic.streamFrame(0).world, WorldFrameCheck::Levelled)
      << "levelled within 2 s of its first sample";
  EXPECT_NEAR(f.logic.streamFrame(0).tilt_rad, 1.92, 0.035);
  EXPECT_TRUE(f.hasFrameEvent("tilted", "world tilted 110."));
  f.run(8.0);
  EXPECT_EQ(f.selected, 0) << "once levelled it is the best-ranked stream";
  EXPECT_LT(f.worst_up_error, 0.02) << "the output never lived in the tilted frame";
}

TEST(FrameChecks, ATiltedWorldDeclaredGravityAlignedIsLevelledOnceItsBodyIsKnown) {
  ResiliencyConfig c = withImu({"tilted", "body"});
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(1.92, Eigen::Vector3d::UnitX()));
  Flight f(c, {inWorld(tilt), {}});
  f.run(12.0);
  EXPECT_TRUE(f.hasFrameEvent("tilted", "declared gravity_aligned, but its world tilted"));
  EXPECT_EQ(f.logic.streamFrame(0).world, WorldFrameCheck::Levelled);
  EXPECT_LT(f.worst_up_error, 0.02) << "the output never lived in the tilted frame";
}

TEST(FrameChecks, WithoutAnImuTheMajorityOfAttitudesLevelsATiltedWorld) {
  ResiliencyConfig c;
  for (const char* name : {"tilted", "a", "b", "c"}) {
    StreamConfig s;
    s.name = name;
    s.rank = static_cast<int>(c.streams.size());
    c.streams.push_back(s);
  }
  c.streams[0].world = WorldFrame::Tilted;
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()));
  Flight f(c, {inWorld(tilt), {}, {}, {}});
  f.run(12.0);
  EXPECT_EQ(f.logic.streamFrame(0).world, WorldFrameCheck::Levelled);
  EXPECT_NEAR(f.logic.streamFrame(0).tilt_rad, 0.6, 0.02);
  EXPECT_TRUE(f.hasFrameEvent("tilted", "measured with the attitudes of"));
  EXPECT_LT(f.worst_up_error, 0.02);
}

TEST(FrameChecks, AnAttitudeThatCannotBeReconciledWithGravityFailsTheStream) {
  // The stream's "world" turns at 0.2 rad/s about x: no constant rotation levels it.
  ResiliencyConfig c = withImu({"wobbly"});
  c.streams[0].has_sensor_to_body = true;  // its body frame is known: only the world is wrong
  Flight f(c, {{}});
  for (double t = 0.05; t <= 8.0; t += 0.05) {
    f.publish[0].q_world = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * t, Eigen::Vector3d::UnitX()));
    f.run(t);
  }
  bool failed = false;
  for (const auto& e : f.events) {
    failed |= e.kind == EventKind::CheckFailed && e.stream == "wobbly" &&
              e.reason.find("frame: attitude cannot be reconciled with gravity") == 0;
  }
  EXPECT_TRUE(failed);
  EXPECT_TRUE(f.hasFrameEvent("wobbly", "cannot be reconciled with gravity in 3 windows"));
  EXPECT_EQ(f.logic.streamFrame(0).world, WorldFrameCheck::Unreconcilable);
  EXPECT_EQ(f.ever_selected.count(0), 0u);
}

TEST(StartUp, TheSelectionWaitsForTheBestRankedStream) {
  ResiliencyConfig c = withImu({"best", "second"});
  c.streams[0].reinit.probation_s = 4.0;  // the best-ranked one turns Healthy 2 s later
  Flight f(c, {{}, {}});
  f.run(10.0);
  EXPECT_EQ(f.ever_selected.count(1), 0u) << "the worse stream was not taken in the meantime";
  EXPECT_EQ(f.selected, 0);
  c.startup_s = 1.0;  // a shorter wait than the best-ranked stream needs
  Flight g(c, {{}, {}});
  g.run(10.0);
  EXPECT_EQ(g.ever_selected.count(1), 1u);
  EXPECT_EQ(g.selected, 0) << "and the best-ranked one takes the output back after return_hold_s";
}

TEST(StreamConfigFrames, SensorToBodyInEveryFormAndItsMistakes) {
  const auto parse = [](const std::string& text) {
    return parseResiliencyConfig(YAML::Load(text), "cfg.yaml");
  };
  const ResiliencyConfig a = parse(
      "streams:\n  - name: cam\n    sensor_to_body: {translation: [0.1, 0, 0], quaternion_xyzw: "
      "[0, 0, 0.7071068, 0.7071068]}\n    world: tilted\n");
  ASSERT_TRUE(a.streams[0].has_sensor_to_body);
  EXPECT_NEAR(a.streams[0].sensor_to_body.p_body_sensor.x(), 0.1, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(a.streams[0].sensor_to_body.q_body_sensor).angle(), M_PI / 2, 1e-6);
  EXPECT_EQ(a.streams[0].world, WorldFrame::Tilted);
  const ResiliencyConfig b = parse(
      "streams:\n  - name: cam\n    sensor_to_body: {T_BS: [0, -1, 0, 0.5,  1, 0, 0, 0,  0, 0, 1, "
      "0,  0, 0, 0, 1]}\n");
  EXPECT_NEAR(b.streams[0].sensor_to_body.p_body_sensor.x(), 0.5, 1e-12);
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream f(dir + "/sensor.yaml");
    f << "%YAML:1.0\nsensor_type: camera\nT_BS:\n  cols: 4\n  rows: 4\n  data: [0, -1, 0, 0.5, "
         "1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n";
  }
  const ResiliencyConfig e = parseResiliencyConfig(
      YAML::Load("streams:\n  - name: cam\n    sensor_to_body: {euroc_sensor_yaml: sensor.yaml}\n"),
      "cfg.yaml", {}, {}, dir);
  EXPECT_LT(e.streams[0].sensor_to_body.q_body_sensor.angularDistance(
                b.streams[0].sensor_to_body.q_body_sensor),
            1e-9);
  const auto error = [&](const std::string& text) {
    try {
      parse(text);
    } catch (const ConfigError& x) {
      return std::string(x.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("streams:\n  - name: a\n    sensor_to_body: {T_BS: [1, 2, 3]}\n")
                .find("cfg.yaml:3: stream 'a'.sensor_to_body.T_BS: expected a list of 16 numbers"),
            std::string::npos);
  EXPECT_NE(error("streams:\n  - name: a\n    sensor_to_body: {T_BS: [2, 0, 0, 0, 0, 1, 0, 0, 0, "
                  "0, 1, 0, 0, 0, 0, 1]}\n")
                .find("not a rotation"),
            std::string::npos);
  EXPECT_NE(error("streams:\n  - name: a\n    sensor_to_body: {}\n").find("give exactly one of"),
            std::string::npos);
  EXPECT_NE(error("streams:\n  - name: a\n    world: [tilted]\n")
                .find("world: expected gravity_aligned, tilted or auto, got 'a list'"),
            std::string::npos);
}

}  // namespace
