#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "estimation/recorded/recorded_data_error.hpp"
#include "estimation/recorded/tum.hpp"

namespace hero::estimation {
namespace {

using ::testing::HasSubstr;

// The message readTum throws for `text`, or "" when it reads fine.
std::string tumError(const std::string& text) {
  std::istringstream in(text);
  try {
    readTum(in, "traj.tum");
  } catch (const RecordedDataError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordedTum, ReadsPosesSkippingCommentsAndBlankLines) {
  std::istringstream in(
      "# timestamp tx ty tz qx qy qz qw\n"
      "\n"
      "1403715274.302140 1 2 3 0 0 0 1\n"
      "   \t\n"
      "1403715274.307143 4 5 6 0 0 0.7071068 0.7071068\r\n");
  const auto poses = readTum(in, "traj.tum");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].stamp_us, 1403715274302140);
  EXPECT_EQ(poses[1].stamp_us, 1403715274307143);
  EXPECT_EQ(poses[0].p, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(poses[1].q.z(), std::sqrt(0.5), 1e-7);
}

TEST(RecordedTum, KeepsMicrosecondsOfEpochStampsWithManyDecimals) {
  std::istringstream in(
      "1403715311.3121430874 0 0 0 0 0 0 1\n1403715311.3621430397 0 0 0 0 0 0 1\n");
  const auto poses = readTum(in, "traj.tum");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].stamp_us, 1403715311312143);
  EXPECT_EQ(poses[1].stamp_us, 1403715311362143);
}

TEST(RecordedTum, NormalisesNearlyUnitQuaternions) {
  std::istringstream in("1 0 0 0 0 0 0 1.005\n");
  const auto poses = readTum(in, "traj.tum");
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_NEAR(poses[0].q.norm(), 1.0, 1e-12);
}

TEST(RecordedTum, WrongColumnCountNamesLineAndCounts) {
  const std::string e = tumError("# header\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n");
  EXPECT_THAT(e, HasSubstr("traj.tum:3:"));
  EXPECT_THAT(e, HasSubstr("expected 8"));
  EXPECT_THAT(e, HasSubstr("got 7"));
}

TEST(RecordedTum, NonNumericFieldNamesColumnAndText) {
  const std::string e = tumError("1 0 0 0 0 0 0 1\n2 0 0 abc 0 0 0 1\n");
  EXPECT_THAT(e, HasSubstr("traj.tum:2:"));
  EXPECT_THAT(e, HasSubstr("column z"));
  EXPECT_THAT(e, HasSubstr("'abc'"));
  EXPECT_THAT(tumError("1x 0 0 0 0 0 0 1\n"), HasSubstr("traj.tum:1: column t is '1x'"));
}

TEST(RecordedTum, NonFiniteValueIsRejected) {
  EXPECT_THAT(tumError("1 nan 0 0 0 0 0 1\n"), HasSubstr("traj.tum:1: column x is 'nan'"));
  EXPECT_THAT(tumError("1 0 0 0 0 0 0 inf\n"), HasSubstr("finite"));
  EXPECT_THAT(tumError("1 0 1e999 0 0 0 0 1\n"), HasSubstr("traj.tum:1: column y"));
}

TEST(RecordedTum, ZeroOrFarFromUnitQuaternionIsRejected) {
  EXPECT_THAT(tumError("1 0 0 0 0 0 0 0\n"), HasSubstr("traj.tum:1: quaternion is zero"));
  const std::string e = tumError("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1.2\n");
  EXPECT_THAT(e, HasSubstr("traj.tum:2: quaternion norm is 1.2"));
  EXPECT_THAT(e, HasSubstr("expected a unit quaternion"));
}

TEST(RecordedTum, TimeNotStrictlyIncreasingGivesBothStamps) {
  const std::string e = tumError("10.5 0 0 0 0 0 0 1\n10.25 0 0 0 0 0 0 1\n");
  EXPECT_THAT(e, HasSubstr("traj.tum:2:"));
  EXPECT_THAT(e, HasSubstr("10.250000"));
  EXPECT_THAT(e, HasSubstr("10.500000"));
}

TEST(RecordedTum, RepeatedStampIsDroppedKeepingTheFirst) {
  std::istringstream in("3 1 0 0 0 0 0 1\n3 2 0 0 0 0 0 1\n4 3 0 0 0 0 0 1\n");
  const auto poses = readTum(in, "traj.tum");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].p.x(), 1.0);
  EXPECT_EQ(poses[1].p.x(), 3.0);
}

TEST(RecordedTum, NanosecondStampsAreReadExactlyNotOverflowed) {
  // Read as seconds these would have overflowed the time base to -9223372036854.775808 s.
  std::istringstream in(
      "1403715274302142976 0 0 0 0 0 0 1\n"
      "1403715274307142999 0 0 0 0 0 0 1\n");
  const auto poses = readTum(in, "traj.tum");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].stamp_us, 1403715274302142);
  EXPECT_EQ(poses[1].stamp_us, 1403715274307142);
}

TEST(RecordedTum, EurocCsvIsRefusedWithAHint) {
  const std::string e = tumError("1403715274302142976,0,0,0,1,0,0,0\n");
  EXPECT_THAT(e, HasSubstr("traj.tum:1: expected 8 columns (t x y z qx qy qz qw), got 1"));
  EXPECT_THAT(e, HasSubstr("a EuRoC CSV?"));
}

TEST(RecordedTum, UnreadableFileNamesThePath) {
  try {
    readTumFile("/nonexistent/dir/run.tum");
    FAIL() << "expected RecordedDataError";
  } catch (const RecordedDataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/run.tum"));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

TEST(RecordedTum, WriteThenReadRoundTripsStampsExactly) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    poses.push_back(StampedPose{1403715274302143 + i * 4999 + (i % 3),
                                Eigen::Vector3d(0.123456789 * i, -12.3456 + i, 1e-3 * i), q});
  }
  poses.push_back(StampedPose{1403715274302143 + 50 * 5000, Eigen::Vector3d(-1.5, 0, 99.75),
                              Eigen::Quaterniond::Identity()});
  std::stringstream file;
  writeTum(file, poses);
  const auto back = readTum(file, "round_trip.tum");
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].stamp_us, poses[i].stamp_us) << i;
    EXPECT_LT((back[i].p - poses[i].p).norm(), 1e-6) << i;
    EXPECT_LT(back[i].q.angularDistance(poses[i].q), 1e-7) << i;
  }
}

TEST(RecordedTum, WritesNegativeStampsExactly) {
  std::stringstream file;
  writeTum(file, {StampedPose{-1500001, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()}});
  EXPECT_THAT(file.str(), HasSubstr("-1.500001 "));
  EXPECT_EQ(readTum(file, "neg.tum").at(0).stamp_us, -1500001);
}

}  // namespace
}  // namespace hero::estimation
