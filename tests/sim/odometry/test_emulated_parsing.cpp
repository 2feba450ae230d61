#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "sim/odometry/emulated_stream.hpp"

using namespace hero::sim;

namespace {

std::string errorOf(const std::string& text) {
  try {
    parseEmulatedStreams(text, "m.yaml");
  } catch (const EnvironmentError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(EmulatedParsing, AbsentKeyMeansNoStreams) {
  EXPECT_TRUE(parseEmulatedStreams("world: w.yaml\n", "m.yaml").empty());
  EXPECT_TRUE(parseEmulatedStreams("emulated_streams:\n", "m.yaml").empty());
}

TEST(EmulatedParsing, KindDefaultsWithOverrides) {
  const std::string text = R"(world: w.yaml
environment: {seed: 1}
emulated_streams:
  - name: vio
    kind: vio
    latency_s: 0.05
    drift: {position_m_per_sqrt_s: 0.02}
    reinit: {max_dust: 0.05, auto: true}
  - name: lio
    kind: lio
    rate_hz: 5
    failure: {dust_clear: 0.6}
  - {name: flow, kind: flow, noise: {height_m: 0.05}, metrics: {nominal_features: 200}}
)";
  const auto specs = parseEmulatedStreams(text, "m.yaml");
  ASSERT_EQ(specs.size(), 3u);
  const EmulatedStreamSpec vio_default = defaultSpec(EmulatedKind::Vio, "x");
  EXPECT_EQ(specs[0].name, "vio");
  EXPECT_EQ(specs[0].kind, EmulatedKind::Vio);
  EXPECT_EQ(specs[0].latency_us, 50'000);
  EXPECT_DOUBLE_EQ(specs[0].drift.position_m_per_sqrt_s, 0.02);
  EXPECT_DOUBLE_EQ(specs[0].drift.yaw_rad_per_sqrt_s, vio_default.drift.yaw_rad_per_sqrt_s);
  EXPECT_DOUBLE_EQ(specs[0].reinit.max_dust, 0.05);
  EXPECT_TRUE(specs[0].reinit.auto_reinit);
  EXPECT_DOUBLE_EQ(specs[0].rate_hz, vio_default.rate_hz);

  const EmulatedStreamSpec lio_default = defaultSpec(EmulatedKind::Lio, "x");
  EXPECT_EQ(specs[1].kind, EmulatedKind::Lio);
  EXPECT_DOUBLE_EQ(specs[1].rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(specs[1].failure.dust_clear, 0.6);
  EXPECT_DOUBLE_EQ(specs[1].failure.dust_opaque, lio_default.failure.dust_opaque);
  EXPECT_EQ(specs[1].latency_us, lio_default.latency_us);

  EXPECT_EQ(specs[2].kind, EmulatedKind::Flow);
  EXPECT_DOUBLE_EQ(specs[2].noise.height_m, 0.05);
  EXPECT_DOUBLE_EQ(specs[2].metrics.nominal_features, 200.0);
  EXPECT_TRUE(specs[2].reinit.auto_reinit);
  for (const auto& s : specs) EXPECT_NO_THROW(EmulatedStream(s, 1));
}

TEST(EmulatedParsing, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(errorOf("a: 1\nemulated_streams:\n  - {name: v, kind: slam}\n"),
            "m.yaml:3: emulated_streams[0].kind: unknown kind 'slam' (expected vio, lio or flow)");
  EXPECT_EQ(errorOf("emulated_streams:\n  - {kind: vio}\n"),
            "m.yaml:2: emulated_streams[0]: missing required key 'name'");
  EXPECT_EQ(errorOf("emulated_streams:\n  - {name: v, kind: vio}\n  - {name: v, kind: lio}\n"),
            "m.yaml:3: emulated_streams[1].name: duplicate stream name 'v'");
  EXPECT_EQ(errorOf("emulated_streams:\n  - name: v\n    kind: vio\n    noise: {positon_m: 1}\n"),
            "m.yaml:4: emulated_streams[0].noise: unknown key 'positon_m'");
  EXPECT_EQ(errorOf("emulated_streams:\n  - name: v\n    kind: vio\n    rate_hz: 0\n"),
            "m.yaml:4: emulated_streams[0].rate_hz: value 0 out of range [0.001, 10000]");
  EXPECT_EQ(errorOf("emulated_streams:\n  - name: v\n    kind: vio\n    reinit: {auto: maybe}\n"),
            "m.yaml:4: emulated_streams[0].reinit.auto: expected true or false, got 'maybe'");
  EXPECT_EQ(
      errorOf("emulated_streams:\n  - name: v\n    kind: lio\n    failure: {dust_opaque: 0.3}\n"),
      "m.yaml:2: emulated_streams[0]: failure.dust_opaque: must exceed failure.dust_clear >= 0");
  EXPECT_EQ(errorOf("emulated_streams: {name: v}\n"),
            "m.yaml:1: emulated_streams: expected a list");
  EXPECT_EQ(errorOf("emulated_streams:\n  - {name: v, kind: vio, colour: red}\n"),
            "m.yaml:2: emulated_streams[0]: unknown key 'colour'");
}

TEST(EmulatedParsing, BooleanGivenAListOrAMapSaysWhatItGot) {
  const std::string head = "emulated_streams:\n  - name: v\n    kind: vio\n";
  EXPECT_EQ(errorOf(head + "    reinit: {auto: [true]}\n"),
            "m.yaml:4: emulated_streams[0].reinit.auto: expected true or false, got a list");
  EXPECT_EQ(errorOf(head + "    reinit:\n      auto:\n        on: true\n"),
            "m.yaml:6: emulated_streams[0].reinit.auto: expected true or false, got a map");
  EXPECT_EQ(errorOf(head + "    reinit: {auto: }\n"),
            "m.yaml:4: emulated_streams[0].reinit.auto: expected true or false, got nothing (an "
            "empty value)");
}

TEST(EmulatedParsing, ConstructorRejectsBadSpecs) {
  EmulatedStreamSpec s = defaultSpec(EmulatedKind::Vio, "v");
  s.failure.lost_quality = 0.9;  // above degraded_quality
  EXPECT_THROW(EmulatedStream(s, 1), EnvironmentError);
  s = defaultSpec(EmulatedKind::Flow, "");
  EXPECT_THROW(EmulatedStream(s, 1), EnvironmentError);
  s = defaultSpec(EmulatedKind::Lio, "l");
  s.rate_hz = -1.0;
  EXPECT_THROW(EmulatedStream(s, 1), EnvironmentError);
}

TEST(EmulatedParsing, ShippedExampleParses) {
  const std::string path =
      std::string(HERO_EXAMPLES_DIR) + "/environment_and_emulated_streams.yaml";
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  std::stringstream text;
  text << in.rdbuf();
  const EnvironmentSpec env = parseEnvironment(text.str(), path);
  EXPECT_EQ(env.dust_clouds.size(), 1u);
  EXPECT_EQ(env.sensor_faults.size(), 2u);
  EXPECT_NO_THROW(Environment{env});
  const auto streams = parseEmulatedStreams(text.str(), path);
  ASSERT_EQ(streams.size(), 3u);
  EXPECT_DOUBLE_EQ(streams[1].failure.dust_clear, 0.6);
  for (const auto& s : streams) EXPECT_NO_THROW(EmulatedStream(s, 1));
}
