#include "mobility_services/mobility_service.hpp"
#include "mobility_services/service_interfaces.hpp"

#include <gtest/gtest.h>

namespace hero::mobility {
namespace {

TEST(MobilityService, NamesRoundTripForEveryService) {
  for (std::size_t i = 0; i < kMobilityServiceCount; ++i) {
    const auto s = static_cast<MobilityService>(i);
    const auto parsed = parseMobilityService(toString(s));
    ASSERT_TRUE(parsed.has_value()) << toString(s);
    EXPECT_EQ(*parsed, s);
  }
}

TEST(MobilityService, NamesAreTheDocumentedSpelling) {
  EXPECT_EQ(toString(MobilityService::Global), "Global");
  EXPECT_EQ(toString(MobilityService::Local), "Local");
  EXPECT_EQ(toString(MobilityService::ZHold), "ZHold");
  EXPECT_EQ(toString(MobilityService::Attitude), "Attitude");
  EXPECT_EQ(toString(MobilityService::OpenLoopLand), "OpenLoopLand");
}

TEST(MobilityService, ParseRejectsAnythingElse) {
  EXPECT_FALSE(parseMobilityService(""));
  EXPECT_FALSE(parseMobilityService("global"));
  EXPECT_FALSE(parseMobilityService("Global "));
  EXPECT_FALSE(parseMobilityService("Z_Hold"));
  EXPECT_FALSE(parseMobilityService("Land"));
}

TEST(MobilityService, OrderIsPreference) {
  EXPECT_LT(MobilityService::Global, MobilityService::Local);
  EXPECT_LT(MobilityService::Local, MobilityService::ZHold);
  EXPECT_LT(MobilityService::ZHold, MobilityService::Attitude);
  EXPECT_LT(MobilityService::Attitude, MobilityService::OpenLoopLand);
}

TEST(WallSide, NamesRoundTripAndOthersAreRefused) {
  for (WallSide s : {WallSide::Centre, WallSide::Left, WallSide::Right}) {
    EXPECT_EQ(parseWallSide(toString(s)), s);
  }
  EXPECT_EQ(toString(WallSide::Left), "left");
  EXPECT_FALSE(parseWallSide("Left").has_value());
  EXPECT_FALSE(parseWallSide("center").has_value());
  EXPECT_EQ(toString(CommandStatus::Succeeded), std::string("Succeeded"));
}

}  // namespace
}  // namespace hero::mobility
