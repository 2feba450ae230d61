#include <gtest/gtest.h>

#include "estimation/consensus_anchors.hpp"
#include "estimation/transform_manager.hpp"

using namespace hero::estimation;
using hero::TimeUs;

namespace {
// True motion: 1 m/s along x with a slow yaw; a stream sees it in its own frame.
StampedPose truth(TimeUs t) {
  const double s = hero::toSeconds(t);
  return StampedPose{t, Eigen::Vector3d(s, 0.1 * s * s, 1.0),
                     Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * s, Eigen::Vector3d::UnitZ()))};
}
StampedPose inFrame(const StampedPose& p, const Eigen::Quaterniond& q, const Eigen::Vector3d& t) {
  return StampedPose{p.stamp_us, q * p.p + t, q * p.q};
}
}  // namespace

TEST(TransformManager, SwitchKeepsOutputContinuous) {
  const Eigen::Quaterniond qa(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d ta(5, -3, 0.2), tb(-10, 4, 1);
  PoseHistory ha(100), hb(100);
  TransformManager tm(200, 0.1, 0.05, true);
  StampedPose prev;
  for (TimeUs t = 0; t <= 4'000'000; t += 50'000) {
    const StampedPose a = inFrame(truth(t), qa, ta);
    const StampedPose b = inFrame(truth(t + 10'000), qb, tb);  // b is sampled 10 ms later
    ha.push(HistoryEntry{a, {}, false});
    hb.push(HistoryEntry{StampedPose{t + 10'000, b.p, b.q}, {}, false});
    const bool use_b = t >= 2'000'000;
    const StampedPose out = use_b ? tm.update(1, StampedPose{t + 10'000, b.p, b.q}, false, hb)
                                  : tm.update(0, a, false, ha);
    if (t > 0) {
      // The output moves exactly as the truth does (frames differ only by a constant transform).
      const StampedPose ta0 = truth(prev.stamp_us), ta1 = truth(out.stamp_us);
      const Eigen::Vector3d true_step = (ta1.p - ta0.p);
      const Eigen::Vector3d out_step = (out.p - prev.p);
      EXPECT_NEAR(out_step.norm(), true_step.norm(), 2e-3) << t;
    }
    if (t == 2'000'000) {
      EXPECT_EQ(tm.lastAnchor(), TransformManager::Anchor::Switch);
    }
    prev = out;
  }
}

TEST(TransformManager, RestartAtNewOriginIsBridgedByVelocity) {
  PoseHistory h(100);
  TransformManager tm(200, 0.1, 0.05, true);
  StampedPose prev;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (TimeUs t = 0; t <= 3'000'000; t += 50'000) {
    const bool restart = t == 1'500'000;
    if (restart) {
      h.clear();
      origin = truth(t).p;  // the stream restarts with its origin where the vehicle now is
    }
    StampedPose s = truth(t);
    s.p -= origin;
    h.push(HistoryEntry{s, {}, false});
    const StampedPose out = tm.update(0, s, restart, h);
    if (t > 0) {
      const double true_step = (truth(t).p - truth(prev.stamp_us).p).norm();
      EXPECT_NEAR((out.p - prev.p).norm(), true_step, 5e-3) << t;
    }
    if (restart) {
      EXPECT_EQ(tm.lastAnchor(), TransformManager::Anchor::Restart);
    }
    prev = out;
  }
}

TEST(TransformManager, RewindRemovesErrorOfAGraduallyFailingSourceWithoutJumps) {
  // Stream a drifts 0.3 m/s in y from t = 2 s; at t = 3 s it is caught and b takes over.
  PoseHistory ha(200), hb(200);
  TransformManager tm(200, 0.1, 0.05, true);
  StampedPose prev;
  double max_step_error = 0.0;
  for (TimeUs t = 0; t <= 12'000'000; t += 50'000) {
    StampedPose a = truth(t);
    if (t > 2'000'000) a.p.y() += 0.3 * hero::toSeconds(t - 2'000'000);
    const StampedPose b = truth(t);
    ha.push(HistoryEntry{a, {}, false});
    hb.push(HistoryEntry{b, {}, false});
    if (t == 3'000'000) tm.rewindOnNextSwitch(2'000'000);
    const StampedPose out =
        t <= 3'000'000 ? tm.update(0, a, false, ha) : tm.update(1, b, false, hb);
    if (t > 3'000'000 && t > 0) {
      const double true_step = (truth(t).p - truth(prev.stamp_us).p).norm();
      max_step_error = std::max(max_step_error, std::abs((out.p - prev.p).norm() - true_step));
    }
    prev = out;
  }
  // 0.3 m of error was in the output at the switch; 0.1 m/s removes it within ~3 s, 5 mm per step.
  EXPECT_LT((prev.p - truth(12'000'000).p).norm(), 1e-6);
  EXPECT_LT(max_step_error, 0.0051);
  EXPECT_TRUE(tm.pendingCorrection().isZero());
}

TEST(ConsensusAnchors, MedianOfAnchoredStreamsIgnoresAnOutlier) {
  // Output and four streams in their own frames; stream 3 has drifted 1 m since it joined.
  PoseHistory out(50);
  std::vector<PoseHistory> s(4, PoseHistory(50));
  const Eigen::Quaterniond body(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  for (TimeUs t = 0; t <= 1'000'000; t += 50'000) {
    const Eigen::Vector3d p(hero::toSeconds(t), 0, 1);
    out.push(HistoryEntry{StampedPose{t, p, body}, {}, false});
    for (int i = 0; i < 4; ++i) {
      const Eigen::Quaterniond frame(Eigen::AngleAxisd(0.5 * i, Eigen::Vector3d::UnitZ()));
      Eigen::Vector3d pi = frame * p + Eigen::Vector3d(i, 2 * i, 0);
      if (i == 3 && t > 500'000) pi += frame * Eigen::Vector3d(0, 1, 0);
      if (i == 1 && t > 500'000) pi += frame * Eigen::Vector3d(0.02, 0, 0);
      s[static_cast<std::size_t>(i)].push(
          HistoryEntry{StampedPose{t, pi, frame * body}, {}, false});
    }
  }
  ConsensusAnchors jury(4);
  // Join everyone on their first half only.
  std::vector<PoseHistory> early(4, PoseHistory(50));
  PoseHistory out_early(50);
  for (std::size_t k = 0; k <= 10; ++k) {
    for (int i = 0; i < 4; ++i)
      early[static_cast<std::size_t>(i)].push(*s[static_cast<std::size_t>(i)].at(k * 50'000));
    out_early.push(*out.at(k * 50'000));
  }
  for (int i = 0; i < 4; ++i)
    ASSERT_TRUE(jury.join(i, early[static_cast<std::size_t>(i)], out_early));
  std::vector<const PoseHistory*> h;
  for (auto& x : s) h.push_back(&x);
  Eigen::Vector3d dp;
  double dyaw = 0.0;
  const std::vector<double> equal(4, 0.0);
  ASSERT_TRUE(jury.residual(h, out, 3, equal, dp, dyaw));
  EXPECT_LT(dp.norm(), 0.011);  // median of {0, 0.02, 0, 1}: the outlier has no say
  EXPECT_NEAR(dyaw, 0.0, 1e-9);
  // The two streams that agree worst with their peers weigh a tenth: the two others decide.
  const std::vector<double> scores{0.0, 9.0, 0.0, 9.0};
  ASSERT_TRUE(jury.residual(h, out, 3, scores, dp, dyaw));
  EXPECT_LT(dp.norm(), 1e-9);
  jury.leave(0);
  jury.leave(1);
  EXPECT_FALSE(jury.residual(h, out, 3, equal, dp, dyaw));  // two jurors are too few
}
