// readTrajectory: TUM and EuRoC CSV, seconds and nanoseconds, detected or given; duplicates
// dropped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "estimation/recorded/euroc_trajectory.hpp"
#include "estimation/recorded/recorded_data_error.hpp"
#include "estimation/recorded/trajectory_file.hpp"
#include "estimation/recorded/tum.hpp"

namespace hero::estimation {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TrajectoryFile read(const std::string& text, const TrajectoryReadOptions& options = {},
                    const std::string& name = "traj.txt") {
  std::istringstream in(text);
  return readTrajectory(in, name, options);
}

// The message readTrajectory throws for `text`, or "" when it reads fine.
std::string readError(const std::string& text, const TrajectoryReadOptions& options = {}) {
  try {
    read(text, options);
  } catch (const RecordedDataError& e) {
    return e.what();
  }
  return "";
}

constexpr TrajectoryReadOptions kSeconds{std::nullopt, TimeUnit::Seconds};
constexpr TrajectoryReadOptions kNanoseconds{std::nullopt, TimeUnit::Nanoseconds};
constexpr TrajectoryReadOptions kTum{TrajectoryFormat::Tum, std::nullopt};
constexpr TrajectoryReadOptions kEuroc{TrajectoryFormat::EurocCsv, std::nullopt};

// A unit quaternion with four different components, so a reader that swaps w and x is caught:
// (w, x, y, z) = (1, 2, 3, 4) / sqrt(30).
const std::string kQxyzw = "0.365148372 0.547722558 0.730296743 0.182574186";
const std::string kQwxyz = "0.182574186,0.365148372,0.547722558,0.730296743";

void expectQuaternion1234(const Eigen::Quaterniond& q) {
  EXPECT_NEAR(q.w(), 1 / std::sqrt(30.0), 1e-8);
  EXPECT_NEAR(q.x(), 2 / std::sqrt(30.0), 1e-8);
  EXPECT_NEAR(q.y(), 3 / std::sqrt(30.0), 1e-8);
  EXPECT_NEAR(q.z(), 4 / std::sqrt(30.0), 1e-8);
}

TEST(RecordedTrajectoryFile, TumWithNanosecondStampsKeepsTheMicroseconds) {
  // 19-digit stamps: through a double (ulp 256 ns here) ...302142976 and ...302143231 could not
  // both be told from their neighbours; as integers they are exact.
  const auto file = read(
      "# t[ns] x y z qx qy qz qw\n"
      "1403715274302142976 1 2 3 " +
      kQxyzw + "\n" +
      "1403715274302143999 4 5 6 0 0 0 1\n"
      "1403715274307143000 7 8 9 0 0 0 1\n");
  EXPECT_EQ(file.format, TrajectoryFormat::Tum);
  EXPECT_EQ(file.time_unit, TimeUnit::Nanoseconds);
  ASSERT_EQ(file.poses.size(), 3u);
  EXPECT_EQ(file.poses[0].stamp_us, 1403715274302142);
  EXPECT_EQ(file.poses[1].stamp_us, 1403715274302143);
  EXPECT_EQ(file.poses[2].stamp_us, 1403715274307143);
  EXPECT_EQ(file.poses[0].p, Eigen::Vector3d(1, 2, 3));
  expectQuaternion1234(file.poses[0].q);
}

TEST(RecordedTrajectoryFile, TumWithSecondStampsRoundsToTheMicrosecond) {
  const auto file =
      read("1403715274.302140 1 2 3 " + kQxyzw + "\n" + "1403715311.3121430874 4 5 6 0 0 0 1\n");
  EXPECT_EQ(file.format, TrajectoryFormat::Tum);
  EXPECT_EQ(file.time_unit, TimeUnit::Seconds);
  ASSERT_EQ(file.poses.size(), 2u);
  EXPECT_EQ(file.poses[0].stamp_us, 1403715274302140);
  EXPECT_EQ(file.poses[1].stamp_us, 1403715311312143);
  expectQuaternion1234(file.poses[0].q);
}

TEST(RecordedTrajectoryFile, EurocCsvWithHeaderAndNoSpaces) {
  const auto file = read(std::string(kEurocTrajectoryHeader) + "\n" + "1403715274302142976,1,2,3," +
                         kQwxyz + "\n" + "1403715274307142976,4,5,6,1,0,0,0\n");
  EXPECT_EQ(file.format, TrajectoryFormat::EurocCsv);
  EXPECT_EQ(file.time_unit, TimeUnit::Nanoseconds);
  ASSERT_EQ(file.poses.size(), 2u);
  EXPECT_EQ(file.poses[0].stamp_us, 1403715274302142);
  EXPECT_EQ(file.poses[1].stamp_us, 1403715274307142);
  EXPECT_EQ(file.poses[1].p, Eigen::Vector3d(4, 5, 6));
  expectQuaternion1234(file.poses[0].q);
}

TEST(RecordedTrajectoryFile, EurocCsvWithSpacesAfterCommasAndWithoutHeader) {
  const auto file = read(
      "1403715274302142976, 1, 2, 3, 0.182574186, 0.365148372, 0.547722558, "
      "0.730296743\r\n"
      "1403715274307142976 ,4 ,5 ,6 ,1 ,0 ,0 ,0\n");
  EXPECT_EQ(file.format, TrajectoryFormat::EurocCsv);
  ASSERT_EQ(file.poses.size(), 2u);
  EXPECT_EQ(file.poses[0].p, Eigen::Vector3d(1, 2, 3));
  expectQuaternion1234(file.poses[0].q);
  EXPECT_EQ(file.poses[1].stamp_us, 1403715274307142);
}

TEST(RecordedTrajectoryFile, EurocGroundTruthWithSeventeenColumnsUsesTheFirstEight) {
  // mav0/state_groundtruth_estimate0/data.csv: pose, then velocity, gyro bias, accel bias.
  const auto file = read(
      "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
      "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad s^-1], "
      "b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], "
      "b_a_RS_S_z [m s^-2]\n"
      "1403715273262142976,0.878612,2.142470,0.947262," +
      kQwxyz +
      ",0.009474,-0.014009,-0.002145,-0.002229,0.020700,0.076350,-0.012492,0.547666,0.069073\n");
  EXPECT_EQ(file.format, TrajectoryFormat::EurocCsv);
  ASSERT_EQ(file.poses.size(), 1u);
  EXPECT_EQ(file.poses[0].stamp_us, 1403715273262142);
  EXPECT_EQ(file.poses[0].p, Eigen::Vector3d(0.878612, 2.142470, 0.947262));
  expectQuaternion1234(file.poses[0].q);
}

TEST(RecordedTrajectoryFile, DetectsTheFormatFromCommasOrTheEurocHeader) {
  EXPECT_EQ(read("1 0 0 0 0 0 0 1\n").format, TrajectoryFormat::Tum);
  EXPECT_EQ(read("# timestamp tx ty tz qx qy qz qw\n1\t0\t0\t0\t0\t0\t0\t1\n").format,
            TrajectoryFormat::Tum);
  EXPECT_EQ(read("1,0,0,0,1,0,0,0\n").format, TrajectoryFormat::EurocCsv);
  EXPECT_EQ(read(std::string(kEurocTrajectoryHeader) + "\n").format, TrajectoryFormat::EurocCsv);
  // A EuRoC header over blank-separated data: read as EuRoC, so the error says what EuRoC wants.
  EXPECT_THAT(readError(std::string(kEurocTrajectoryHeader) + "\n1 0 0 0 1 0 0 0\n"),
              HasSubstr("traj.txt:2: expected at least 8 comma-separated columns"));
  EXPECT_EQ(read("").format, TrajectoryFormat::Tum);
  EXPECT_EQ(read("").time_unit, TimeUnit::Seconds);
  EXPECT_TRUE(read("# only a comment\n\n").poses.empty());
}

TEST(RecordedTrajectoryFile, GivenFormatIsNotDetected) {
  EXPECT_EQ(read("", kEuroc).format, TrajectoryFormat::EurocCsv);
  const std::string e = readError("1,0,0,0,0,0,0,1\n", kTum);
  EXPECT_THAT(e, HasSubstr("traj.txt:1: expected 8 columns (t x y z qx qy qz qw), got 1"));
  EXPECT_THAT(e, HasSubstr("comma-separated: a EuRoC CSV? read it as format euroc_csv"));
  EXPECT_THAT(readError("1 0 0 0 1 0 0 0\n", kEuroc),
              HasSubstr("traj.txt:1: expected at least 8 comma-separated columns"));
}

TEST(RecordedTrajectoryFile, GivenTimeUnitIsNotDetected) {
  // A simulator clock in nanoseconds from 0: under the threshold, so auto reads seconds ...
  const std::string sim_clock = "0 0 0 0 0 0 0 1\n5000000 1 0 0 0 0 0 1\n";
  const auto as_detected = read(sim_clock);
  EXPECT_EQ(as_detected.time_unit, TimeUnit::Seconds);
  EXPECT_EQ(as_detected.poses.at(1).stamp_us, 5'000'000'000'000);
  // ... and time_unit ns says what it is.
  const auto as_given = read(sim_clock, kNanoseconds);
  EXPECT_EQ(as_given.time_unit, TimeUnit::Nanoseconds);
  EXPECT_EQ(as_given.poses.at(1).stamp_us, 5'000);
  // Seconds given for a file of small stamps, nanoseconds for one of epoch seconds.
  EXPECT_EQ(read("12.5 0 0 0 0 0 0 1\n", kSeconds).poses.at(0).stamp_us, 12'500'000);
  EXPECT_EQ(read("1403715274.5 0 0 0 0 0 0 1\n", kNanoseconds).poses.at(0).stamp_us, 1403715);
  // A given unit is not checked against the magnitude of later lines.
  EXPECT_EQ(read("1 0 0 0 0 0 0 1\n1403715274302142976 0 0 0 0 0 0 1\n", kNanoseconds)
                .poses.at(1)
                .stamp_us,
            1403715274302142);
}

TEST(RecordedTrajectoryFile, NanosecondsConvertExactlyIncludingNegativeAndShortStamps) {
  const auto file = read(
      "-1500001999 0 0 0 0 0 0 1\n-999 0 0 0 0 0 0 1\n+1000 0 0 0 0 0 0 1\n"
      "9223372036854775807 0 0 0 0 0 0 1\n",
      kNanoseconds);
  ASSERT_EQ(file.poses.size(), 4u);
  EXPECT_EQ(file.poses[0].stamp_us, -1500001);  // truncated toward zero
  EXPECT_EQ(file.poses[1].stamp_us, 0);
  EXPECT_EQ(file.poses[2].stamp_us, 1);
  EXPECT_EQ(file.poses[3].stamp_us, 9223372036854775);
}

TEST(RecordedTrajectoryFile, StampOfTheOtherMagnitudeOnALaterLineNamesBothLines) {
  const std::string e = readError(
      "# header\n1403715274302142976 0 0 0 0 0 0 1\n1403715274307142976 0 0 0 0 0 0 1\n"
      "1403715274.312143 0 0 0 0 0 0 1\n");
  EXPECT_THAT(e,
              HasSubstr("traj.txt:4: column t is '1403715274.312143', seconds by its magnitude"));
  EXPECT_THAT(e, HasSubstr("line 2's stamp made the file's time unit nanoseconds"));
  EXPECT_THAT(e, HasSubstr("expected every stamp in one unit"));
  EXPECT_THAT(readError("10 0 0 0 0 0 0 1\n1e11 0 0 0 0 0 0 1\n"),
              HasSubstr("traj.txt:2: column t is '1e11', nanoseconds by its magnitude"));
}

TEST(RecordedTrajectoryFile, StampOutOfTheTimeBaseIsAnErrorWithAUnitHint) {
  const std::string as_seconds = readError("1403715274302142976 0 0 0 0 0 0 1\n", kSeconds);
  EXPECT_THAT(as_seconds, HasSubstr("traj.txt:1: column t is '1403715274302142976', out of range"));
  EXPECT_THAT(as_seconds, HasSubstr("read it with time_unit ns or auto"));
  EXPECT_THAT(as_seconds, ::testing::Not(HasSubstr("-9223372036854")));
  // 25 digits: more than 2^63 microseconds whatever the unit.
  EXPECT_THAT(readError("1234567890123456789012345,0,0,0,1,0,0,0\n"),
              HasSubstr("traj.txt:1: column timestamp is '1234567890123456789012345', out of "
                        "range of the microsecond time base when read as nanoseconds"));
  EXPECT_THAT(readError("-1e300 0 0 0 0 0 0 1\n", kNanoseconds),
              HasSubstr("traj.txt:1: column t is '-1e300', out of range"));
}

TEST(RecordedTrajectoryFile, RepeatedStampIsDroppedAndCountedKeepingTheFirst) {
  const auto file = read(
      "1 1 0 0 0 0 0 1\n"
      "1 2 0 0 0 0 0 1\n"  // line 2: dropped
      "2 3 0 0 0 0 0 1\n"
      "2.0000001 4 0 0 0 0 0 1\n"  // line 4: the same microsecond
      "2 5 0 0 0 0 0 1\n"          // line 5: dropped again
      "3 6 0 0 0 0 0 1\n");
  ASSERT_EQ(file.poses.size(), 3u);
  EXPECT_EQ(file.poses[0].p.x(), 1.0);
  EXPECT_EQ(file.poses[1].p.x(), 3.0);
  EXPECT_EQ(file.poses[2].p.x(), 6.0);
  EXPECT_EQ(file.duplicates_dropped, 3u);
  EXPECT_THAT(file.duplicate_lines, ElementsAre(2u, 4u, 5u));
  EXPECT_EQ(duplicatesNote(file, "traj.txt"),
            "traj.txt: dropped 3 lines repeating the previous line's timestamp (lines 2, 4, 5), "
            "kept the first of each");
  EXPECT_EQ(duplicatesNote(read("1 0 0 0 0 0 0 1\n"), "traj.txt"), "");
}

TEST(RecordedTrajectoryFile, ManyDuplicatesAreAllCountedAndTheFirstFewListed) {
  std::string text = "1000000000000000000,0,0,0,1,0,0,0\n";
  for (int i = 0; i < 8; ++i) text += "1000000000000000999,0,0,0,1,0,0,0\n";
  const auto file = read(text);
  EXPECT_EQ(file.poses.size(), 1u);
  EXPECT_EQ(file.duplicates_dropped, 8u);
  EXPECT_THAT(file.duplicate_lines, ElementsAre(2u, 3u, 4u, 5u, 6u));
  EXPECT_THAT(duplicatesNote(file, "e.csv"), HasSubstr("dropped 8 lines"));
  EXPECT_THAT(duplicatesNote(file, "e.csv"), HasSubstr("(lines 2, 3, 4, 5, 6, ...)"));
}

TEST(RecordedTrajectoryFile, StampGoingBackIsAnErrorNamingTheLineAndBothStamps) {
  const std::string e = readError("10.5 0 0 0 0 0 0 1\n10.5 0 0 0 0 0 0 1\n10.25 0 0 0 0 0 0 1\n");
  EXPECT_THAT(e, HasSubstr("traj.txt:3:"));
  EXPECT_THAT(e, HasSubstr("10.250000"));
  EXPECT_THAT(e, HasSubstr("10.500000"));
  const std::string ns =
      readError("1403715274302142976,0,0,0,1,0,0,0\n1403715274297142976,0,0,0,1,0,0,0\n");
  EXPECT_THAT(ns, HasSubstr("traj.txt:2: time 1403715274.297142 s does not come after"));
  EXPECT_THAT(ns, HasSubstr("1403715274.302142 s"));
}

TEST(RecordedTrajectoryFile, BadEurocLinesNameFileLineAndColumn) {
  const std::string ok = "1403715274302142976,0,0,0,1,0,0,0\n";
  EXPECT_THAT(readError(ok + "1403715274307142976,0,0,0,1,0,0\n"),
              HasSubstr("traj.txt:2: expected at least 8 comma-separated columns (#timestamp "
                        "[ns], p_RS_R_x, p_RS_R_y, p_RS_R_z, q_RS_w, q_RS_x, q_RS_y, q_RS_z), got "
                        "7"));
  EXPECT_THAT(readError(ok + "1403715274307142976,0,abc,0,1,0,0,0\n"),
              HasSubstr("traj.txt:2: column p_RS_R_y is 'abc', expected a number"));
  EXPECT_THAT(readError(ok + "1403715274307142976,0,0,,1,0,0,0\n"),
              HasSubstr("traj.txt:2: column p_RS_R_z is '', expected a number"));
  EXPECT_THAT(readError("1403715274302142976x,0,0,0,1,0,0,0\n"),
              HasSubstr("traj.txt:1: column timestamp is '1403715274302142976x'"));
  EXPECT_THAT(readError(ok + "1403715274307142976,nan,0,0,1,0,0,0\n"),
              HasSubstr("traj.txt:2: column p_RS_R_x is 'nan', expected a finite number"));
  EXPECT_THAT(readError(ok + "1403715274307142976,0,0,0,0,0,0,0\n"),
              HasSubstr("traj.txt:2: quaternion is zero, expected a unit quaternion q_RS_w q_RS_x "
                        "q_RS_y q_RS_z"));
  EXPECT_THAT(readError(ok + "1403715274307142976,0,0,0,1.2,0,0,0\n"),
              HasSubstr("traj.txt:2: quaternion norm is 1.2, expected a unit quaternion"));
}

TEST(RecordedTrajectoryFile, BadTumLinesNameFileLineAndColumn) {
  EXPECT_THAT(readError("# h\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n"),
              HasSubstr("traj.txt:3: expected 8 columns (t x y z qx qy qz qw), got 7"));
  EXPECT_THAT(readError("1 0 0 0 0 0 0 1 9\n"), HasSubstr("traj.txt:1: expected 8 columns"));
  EXPECT_THAT(readError("1 0 0 inf 0 0 0 1\n"),
              HasSubstr("traj.txt:1: column z is 'inf', expected a finite number"));
  EXPECT_THAT(readError("1 0 0 0 0 0 0 0\n"),
              HasSubstr("traj.txt:1: quaternion is zero, expected a unit quaternion qx qy qz qw"));
}

TEST(RecordedTrajectoryFile, UnreadableFileNamesThePath) {
  try {
    readTrajectoryFile("/nonexistent/dir/run.csv");
    FAIL() << "expected RecordedDataError";
  } catch (const RecordedDataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/run.csv: cannot open for reading"));
  }
}

std::vector<StampedPose> someTrajectory() {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    poses.push_back(StampedPose{1403715274302143 + i * 4999 + (i % 3),
                                Eigen::Vector3d(0.123456789 * i, -12.3456 + i, 1e-3 * i), q});
  }
  return poses;
}

void expectSamePoses(const std::vector<StampedPose>& back, const std::vector<StampedPose>& poses) {
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].stamp_us, poses[i].stamp_us) << i;
    EXPECT_LT((back[i].p - poses[i].p).norm(), 1e-6) << i;
    EXPECT_LT(back[i].q.angularDistance(poses[i].q), 1e-7) << i;
  }
}

TEST(RecordedTrajectoryFile, EurocWriterRoundTripsStampsExactly) {
  const auto poses = someTrajectory();
  std::stringstream text;
  writeEurocTrajectory(text, poses);
  EXPECT_EQ(text.str().substr(0, text.str().find('\n')), kEurocTrajectoryHeader);
  EXPECT_THAT(text.str(), HasSubstr("\n1403715274302143000,0,-12.3456,0,1,0,0,0\n"));
  const auto back = readTrajectory(text, "round_trip.csv");
  EXPECT_EQ(back.format, TrajectoryFormat::EurocCsv);
  EXPECT_EQ(back.time_unit, TimeUnit::Nanoseconds);
  expectSamePoses(back.poses, poses);
}

TEST(RecordedTrajectoryFile, TumNanosecondWriterRoundTripsStampsExactly) {
  const auto poses = someTrajectory();
  std::stringstream text;
  writeTum(text, poses, TimeUnit::Nanoseconds);
  EXPECT_EQ(text.str().substr(0, text.str().find(' ')), "1403715274302143000");
  const auto back = readTrajectory(text, "round_trip.tum");
  EXPECT_EQ(back.format, TrajectoryFormat::Tum);
  EXPECT_EQ(back.time_unit, TimeUnit::Nanoseconds);
  expectSamePoses(back.poses, poses);
  std::stringstream zero;
  writeTum(zero, {StampedPose{}}, TimeUnit::Nanoseconds);
  EXPECT_EQ(zero.str(), "0 0 0 0 0 0 0 1\n");
}

TEST(RecordedTrajectoryFile, FormatAndUnitNamesRoundTrip) {
  for (const TrajectoryFormat f : {TrajectoryFormat::Tum, TrajectoryFormat::EurocCsv}) {
    EXPECT_EQ(trajectoryFormatFromName(formatName(f)), f);
  }
  for (const TimeUnit u : {TimeUnit::Seconds, TimeUnit::Nanoseconds}) {
    EXPECT_EQ(timeUnitFromName(timeUnitName(u)), u);
  }
  EXPECT_EQ(formatName(TrajectoryFormat::EurocCsv), "euroc_csv");
  EXPECT_EQ(timeUnitName(TimeUnit::Nanoseconds), "ns");
  EXPECT_EQ(trajectoryFormatFromName("auto"), std::nullopt);
  EXPECT_EQ(timeUnitFromName("us"), std::nullopt);
}

}  // namespace
}  // namespace hero::estimation
