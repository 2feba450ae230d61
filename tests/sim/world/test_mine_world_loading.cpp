// Loading mine descriptions: what a user gets back for good files and for each kind of mistake.
#include "sim/world/mine_world.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hero::sim {
namespace {

// The message of the WorldError that parsing `yaml` throws (fails the test when none is thrown).
std::string errorOf(const std::string& yaml) {
  try {
    parseMineDescription(yaml, "bad.yaml");
  } catch (const WorldError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return {};
}

const std::string kTunnel =
    "name: t\n"
    "segments:\n"
    "  - name: main\n"
    "    points: [[0, 0, 0], [10, 0, 0]]\n"
    "    width_m: 4\n"
    "    height_m: 3\n";

TEST(MineWorldLoading, MinimalTunnelGetsDefaults) {
  const MineDescription d = parseMineDescription(kTunnel, "t.yaml");
  EXPECT_EQ(d.name, "t");
  EXPECT_DOUBLE_EQ(d.resolution_m, 0.1);
  ASSERT_EQ(d.segments.size(), 1u);
  EXPECT_EQ(d.segments[0].width_m, (std::vector<double>{4.0, 4.0}));
  EXPECT_EQ(d.segments[0].height_m, (std::vector<double>{3.0, 3.0}));
  EXPECT_TRUE(d.segments[0].end_junctions[0].empty());
  EXPECT_FALSE(d.outside.has_value());
}

TEST(MineWorldLoading, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(errorOf(kTunnel + "    colour: grey\n"),
            "bad.yaml:7: segments[0]: unknown key 'colour'");
}

TEST(MineWorldLoading, OutOfRangeNumberNamesKeyAndRange) {
  EXPECT_EQ(errorOf("name: t\nresolution_m: 5\nsegments: []\n"),
            "bad.yaml:2: resolution_m: value 5 out of range [0.02, 1]");
}

TEST(MineWorldLoading, ProfileListMustMatchPoints) {
  const std::string yaml =
      "name: t\nsegments:\n  - name: main\n    points: [[0, 0, 0], [10, 0, 0]]\n"
      "    width_m: [4, 4, 4]\n    height_m: 3\n";
  EXPECT_EQ(errorOf(yaml),
            "bad.yaml:5: segments[0].width_m: expected a number or a list of 2 numbers (one per "
            "point)");
}

TEST(MineWorldLoading, MissingProfileWithoutDefaultsIsAnError) {
  const std::string yaml =
      "name: t\nsegments:\n  - name: main\n    points: [[0, 0, 0], [10, 0, 0]]\n"
      "    height_m: 3\n";
  EXPECT_EQ(errorOf(yaml),
            "bad.yaml:3: segments[0]: missing required key 'width_m' (and no defaults.width_m)");
}

TEST(MineWorldLoading, UnknownJunctionIsNamed) {
  const std::string yaml =
      "name: t\nsegments:\n  - name: main\n    points: [j9, [10, 0, 0]]\n"
      "    width_m: 4\n    height_m: 3\n";
  EXPECT_EQ(errorOf(yaml), "bad.yaml:4: segments[0].points[0]: unknown junction 'j9'");
}

TEST(MineWorldLoading, JunctionOnlyAtSegmentEnds) {
  const std::string yaml =
      "name: t\njunctions:\n  - {name: j, at: [5, 0, 0]}\nsegments:\n  - name: main\n"
      "    points: [[0, 0, 0], j, [10, 0, 0]]\n    width_m: 4\n    height_m: 3\n";
  EXPECT_EQ(errorOf(yaml),
            "bad.yaml:6: segments[0].points[1]: a junction may only be the first or the last "
            "point of a segment");
}

TEST(MineWorldLoading, VerticalStepIsRejected) {
  const std::string yaml =
      "name: t\nsegments:\n  - name: main\n    points: [[0, 0, 0], [0, 0, 5]]\n"
      "    width_m: 4\n    height_m: 3\n";
  EXPECT_NE(errorOf(yaml).find("bad.yaml:4: segments[0].points[1]: less than 0.1 m horizontally"),
            std::string::npos);
}

TEST(MineWorldLoading, BadPointAndChamberShapeAndDuplicateName) {
  EXPECT_EQ(errorOf("name: t\nsegments:\n  - name: main\n    points: [[0, 0], [10, 0, 0]]\n"
                    "    width_m: 4\n    height_m: 3\n"),
            "bad.yaml:4: segments[0].points[0]: expected [x, y, z] in metres");
  EXPECT_EQ(errorOf(kTunnel + "chambers:\n  - {name: c, shape: cone, center: [0, 0, 0], "
                              "size_m: [1, 1, 1]}\n"),
            "bad.yaml:8: chambers[0].shape: expected 'box' or 'ellipsoid', got 'cone'");
  EXPECT_EQ(errorOf(kTunnel + "chambers:\n  - {name: main, shape: box, center: [0, 0, 0], "
                              "size_m: [1, 1, 1]}\n"),
            "bad.yaml:8: chambers[0].name: 'main' is already used by another element");
}

TEST(MineWorldLoading, RoughnessMustLeaveTheTunnelOpen) {
  EXPECT_NE(errorOf(kTunnel + "    roughness: {amplitude_m: 1.0}\n")
                .find("segments[0].roughness.amplitude_m: roughness amplitude 1 m exceeds"),
            std::string::npos);
}

TEST(MineWorldLoading, MalformedYamlAndMissingFile) {
  EXPECT_EQ(errorOf("name: t\nsegments: [\n").rfind("bad.yaml:", 0), 0u);
  EXPECT_THROW(loadMineDescription("/nonexistent/world.yaml"), WorldError);
  EXPECT_EQ(errorOf("name: t\n"),
            "bad.yaml:1: (root): a world needs at least one entry in "
            "'segments'");
}

TEST(MineWorldLoading, ShippedWorldsParse) {
  for (const char* name : {"test_tunnel", "mine_entrance", "deep_mine"}) {
    const MineDescription d =
        loadMineDescription(std::string(HERO_WORLDS_DIR) + "/" + name + ".yaml");
    EXPECT_EQ(d.name, name);
  }
}

}  // namespace
}  // namespace hero::sim
