// The entries HeRO writes into a tree: which keys, their types, what the writer puts in them for
// each row of the quality -> mobility table, and the service names scripts see.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "domain_test_tree.hpp"

namespace hero::bt::domain::testing {
namespace {

using mobility::MobilityService;
using ::testing::HasSubstr;

TEST(HeroEntries, DeclaresEveryKeyTheExecutiveWritesWithItsType) {
  LoadOptions options;
  declareHeroEntries(options);
  const std::map<std::string, ValueType> expected{
      {"quality_p", ValueType::Bool},
      {"quality_gpz", ValueType::Bool},
      {"quality_vxy", ValueType::Bool},
      {"quality_vz", ValueType::Bool},
      {"quality_att", ValueType::Bool},
      {"service_global", ValueType::Bool},
      {"service_local", ValueType::Bool},
      {"service_zhold", ValueType::Bool},
      {"service_attitude", ValueType::Bool},
      {"service_open_loop_land", ValueType::Bool},
      {"best_service", ValueType::Int},
      {"hero_valid", ValueType::Bool},
      {"hero_stamp_us", ValueType::Int},
      {"hero_selected_stream", ValueType::Int},
      {"service_global_since_us", ValueType::Int},
      {"service_local_since_us", ValueType::Int},
      {"service_zhold_since_us", ValueType::Int},
      {"service_attitude_since_us", ValueType::Int},
      {"service_open_loop_land_since_us", ValueType::Int},
      // From outside the stack (outside_inputs.hpp).
      {"battery_fraction", ValueType::Double},
      {"vehicle_armed", ValueType::Bool},
      {"operator_command", ValueType::Int},
      {"operator_command_us", ValueType::Int},
  };
  EXPECT_EQ(options.root_entries, expected);
}

TEST(HeroEntries, KeepsOtherRootEntriesAndRefusesAConflictingType) {
  LoadOptions options;
  options.root_entries = {{"battery_pct", ValueType::Double}, {"best_service", ValueType::Int}};
  declareHeroEntries(options);
  EXPECT_EQ(options.root_entries.at("battery_pct"), ValueType::Double);

  LoadOptions conflicting;
  conflicting.root_entries = {{"quality_p", ValueType::String}};
  try {
    declareHeroEntries(conflicting);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'quality_p'"));
    EXPECT_THAT(e.what(), HasSubstr("string"));
    EXPECT_THAT(e.what(), HasSubstr("bool"));
  }
}

TEST(HeroEnums, ServiceNamesHaveTheMobilityServiceValues) {
  script::EnumRegistry enums;
  registerHeroEnums(enums);
  EXPECT_EQ(enums.lookup("Global"), 0);
  EXPECT_EQ(enums.lookup("Local"), 1);
  EXPECT_EQ(enums.lookup("ZHold"), 2);
  EXPECT_EQ(enums.lookup("Attitude"), 3);
  EXPECT_EQ(enums.lookup("OpenLoopLand"), 4);
  registerHeroEnums(enums);  // again: harmless
  script::EnumRegistry clash;
  clash.registerEnum("Local", 7);
  EXPECT_THROW(registerHeroEnums(clash), std::invalid_argument);
}

bool boolAt(const Blackboard& bb, const char* key) {
  const Entry* e = bb.get(key);
  EXPECT_NE(e, nullptr) << key;
  if (e == nullptr) return false;
  EXPECT_TRUE(e->has_value) << key;
  EXPECT_EQ(e->value.type, ValueType::Bool) << key;
  return e->value.b;
}

std::int64_t intAt(const Blackboard& bb, const char* key) {
  const Entry* e = bb.get(key);
  EXPECT_NE(e, nullptr) << key;
  if (e == nullptr) return -100;
  EXPECT_TRUE(e->has_value) << key;
  EXPECT_EQ(e->value.type, ValueType::Int) << key;
  return e->value.i;
}

struct Expected {
  bool global, local, zhold, attitude, open_loop_land;
  MobilityService best;
};

void expectServices(const Blackboard& bb, const Expected& x) {
  EXPECT_EQ(boolAt(bb, "service_global"), x.global);
  EXPECT_EQ(boolAt(bb, "service_local"), x.local);
  EXPECT_EQ(boolAt(bb, "service_zhold"), x.zhold);
  EXPECT_EQ(boolAt(bb, "service_attitude"), x.attitude);
  EXPECT_EQ(boolAt(bb, "service_open_loop_land"), x.open_loop_land);
  EXPECT_EQ(intAt(bb, "best_service"), static_cast<std::int64_t>(x.best));
}

TEST(HeroBlackboardWriter, WritesTheQualityVectorAndTheServicesOfEachTableRow) {
  Blackboard bb;
  HeroBlackboardWriter writer(bb);

  writer.write(kRow1, 0);
  EXPECT_TRUE(boolAt(bb, "quality_p"));
  EXPECT_TRUE(boolAt(bb, "quality_att"));
  expectServices(bb, {true, true, true, true, true, MobilityService::Global});

  writer.write(kRow2, 0);
  EXPECT_FALSE(boolAt(bb, "quality_p"));
  EXPECT_TRUE(boolAt(bb, "quality_gpz"));
  expectServices(bb, {false, true, true, true, true, MobilityService::Local});

  writer.write(kRow3, 0);
  EXPECT_FALSE(boolAt(bb, "quality_gpz"));
  expectServices(bb, {false, true, false, true, true, MobilityService::Local});

  writer.write(kRow4, 0);
  EXPECT_FALSE(boolAt(bb, "quality_vxy"));
  EXPECT_TRUE(boolAt(bb, "quality_vz"));
  expectServices(bb, {false, false, true, true, true, MobilityService::ZHold});

  writer.write(kRow5, 0);
  EXPECT_FALSE(boolAt(bb, "quality_vz"));
  EXPECT_TRUE(boolAt(bb, "quality_att"));
  expectServices(bb, {false, false, false, true, true, MobilityService::Attitude});

  writer.write(kImuFailed, 0);
  EXPECT_TRUE(boolAt(bb, "quality_p"));
  EXPECT_FALSE(boolAt(bb, "quality_att"));
  expectServices(bb, {false, false, false, false, true, MobilityService::OpenLoopLand});
}

TEST(HeroBlackboardWriter, WritesTheStateFactsWithTheQuality) {
  Blackboard bb;
  HeroBlackboardWriter writer(bb);
  estimation::HeroState state;
  state.stamp_us = 1'234'567;
  state.valid = true;
  state.selected = 2;
  state.quality = kRow2;
  writer.write(state, 0);
  EXPECT_TRUE(boolAt(bb, "hero_valid"));
  EXPECT_EQ(intAt(bb, "hero_stamp_us"), 1'234'567);
  EXPECT_EQ(intAt(bb, "hero_selected_stream"), 2);
  EXPECT_FALSE(boolAt(bb, "quality_p"));
  expectServices(bb, {false, true, true, true, true, MobilityService::Local});

  state = estimation::HeroState{};  // before the first selection
  writer.write(state, 0);
  EXPECT_FALSE(boolAt(bb, "hero_valid"));
  EXPECT_EQ(intAt(bb, "hero_selected_stream"), -1);
  expectServices(bb, {false, false, false, false, true, MobilityService::OpenLoopLand});
}

TEST(HeroBlackboardWriter, EveryWriteBumpsTheEntrySequence) {
  Blackboard bb;
  HeroBlackboardWriter writer(bb);
  writer.write(kRow1, 0);
  const std::uint64_t first = bb.get("quality_p")->sequence;
  writer.write(kRow1, 0);
  EXPECT_EQ(bb.get("quality_p")->sequence, first + 1);
}

TEST(HeroBlackboardWriter, WritesTheRootBlackboardWhenGivenAChild) {
  Blackboard root;
  Blackboard child(&root);
  HeroBlackboardWriter writer(child);
  writer.write(kRow4, 0);
  expectServices(root, {false, false, true, true, true, MobilityService::ZHold});
  EXPECT_EQ(child.get("best_service"), nullptr);
}

TEST(HeroBlackboardWriter, RefusesATreeThatUsesAHeroKeyWithAnotherType) {
  Blackboard bb;
  bb.declare("best_service", ValueType::String);
  EXPECT_THROW(HeroBlackboardWriter{bb}, TypeConflict);
}

}  // namespace
}  // namespace hero::bt::domain::testing
