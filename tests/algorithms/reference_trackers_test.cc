#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "algorithms/reference/oracle.h"
#include "algorithms/reference/perturbed_oracle.h"
#include "algorithms/tracker_registry.h"
#include "sim/core/errors.h"

namespace gaitbench::algorithms {
namespace {

// A truth that moves: joint j at (j, frame / 100, 1) m.
ReferenceTruth truth_at(int frame) {
  ReferenceTruth truth;
  for (int j = 0; j < 23; ++j) {
    truth.p_RJ[j] = Eigen::Vector3d(j, frame / 100.0, 1.0);
    truth.visible[j] = true;
  }
  truth.angles_rad = {{"knee_flexion_l", 0.01 * frame}};
  return truth;
}

std::unique_ptr<Tracker> make(const std::string& spec) {
  TrackerRegistry registry;
  register_builtin_trackers(registry);
  return registry.create(parse_tracker_spec(spec));
}

TEST(OracleTest, HandsBackTheTruthAndRefusesToRunWithout) {
  auto oracle = make("oracle");
  const ReferenceTruth truth = truth_at(7);
  FrameSet frames;
  frames.stamp = sim::Stamp::from_ns(123);
  frames.truth = &truth;
  const Estimate e = oracle->process(frames);
  EXPECT_EQ(e.stamp.ns, 123);
  for (int j = 0; j < 23; ++j) {
    ASSERT_TRUE(e.joints[j]);
    EXPECT_EQ(e.joints[j]->p_RJ, truth.p_RJ[j]);
  }
  EXPECT_EQ(e.angles_rad, truth.angles_rad);
  frames.truth = nullptr;
  EXPECT_THROW(oracle->process(frames), std::logic_error);
}

struct Stats {
  double mean_error = 0;
  double mean_dx = 0;
  double present = 0;
};

Stats run(Tracker& tracker, int n, int delay_frames = 0) {
  Stats s;
  int errors = 0;
  int slots = 0;
  for (int i = 0; i < n; ++i) {
    const ReferenceTruth truth = truth_at(i);
    FrameSet frames;
    frames.frame = i;
    frames.stamp = sim::Stamp::of_frame(i, 30.0);
    frames.truth = &truth;
    const Estimate e = tracker.process(frames);
    if (i < delay_frames) continue;
    const ReferenceTruth expected = truth_at(i - delay_frames);
    for (int j = 0; j < 23; ++j) {
      ++slots;
      if (!e.joints[j]) continue;
      const Eigen::Vector3d d = e.joints[j]->p_RJ - expected.p_RJ[j];
      s.mean_error += d.norm();
      s.mean_dx += d.x();
      ++errors;
    }
  }
  s.mean_error /= errors;
  s.mean_dx /= errors;
  s.present = static_cast<double>(errors) / slots;
  return s;
}

TEST(PerturbedOracleTest, NoiseGivesTheMaxwellMean) {
  auto tracker = make("perturbed_oracle:sigma_m=0.02");
  const Stats s = run(*tracker, 2000);
  // 46000 Maxwell samples: the standard error of the mean is 0.2 % of it.
  EXPECT_NEAR(s.mean_error, 0.02 * std::sqrt(8.0 / std::numbers::pi), 0.02 * 1.596 * 0.01);
  EXPECT_NEAR(s.mean_dx, 0.0, 0.001);
  EXPECT_EQ(s.present, 1.0);
}

TEST(PerturbedOracleTest, BiasShiftsXAndDropoutEmptiesThatShare) {
  auto biased = make("perturbed_oracle:bias_m=0.05");
  const Stats b = run(*biased, 100);
  EXPECT_NEAR(b.mean_dx, 0.05, 1e-12);
  EXPECT_NEAR(b.mean_error, 0.05, 1e-12);
  auto dropping = make("perturbed_oracle:dropout=0.3");
  const Stats d = run(*dropping, 2000);
  EXPECT_NEAR(d.present, 0.7, 0.01);  // binomial sd 0.002
  EXPECT_NEAR(d.mean_error, 0.0, 1e-12);
}

TEST(PerturbedOracleTest, DelayAnswersWithTheTruthThatOld) {
  auto delayed = make("perturbed_oracle:delay_s=0.1");
  FrameSet frames;
  const ReferenceTruth first = truth_at(0);
  frames.truth = &first;
  frames.stamp = sim::Stamp::of_frame(0, 30.0);
  auto none = delayed->process(frames);
  EXPECT_FALSE(none.joints[0]);  // nothing 0.1 s old yet
  delayed->reset();
  const Stats s = run(*delayed, 300, 3);  // 0.1 s at 30 Hz: three frames back
  EXPECT_NEAR(s.mean_error, 0.0, 1e-12);
}

TEST(PerturbedOracleTest, SameSeedSameEstimatesAfterReset) {
  auto a = make("perturbed_oracle:sigma_m=0.01,dropout=0.2,seed=5");
  const Stats first = run(*a, 50);
  a->reset();
  const Stats again = run(*a, 50);
  EXPECT_EQ(first.mean_error, again.mean_error);
  auto b = make("perturbed_oracle:sigma_m=0.01,dropout=0.2,seed=6");
  EXPECT_NE(run(*b, 50).mean_error, first.mean_error);
}

TEST(TrackerParamsTest, UnknownKeyListsTheParametersAndBadValuesAreInputErrors) {
  try {
    make("perturbed_oracle:sigma=0.1");
    FAIL() << "unknown key accepted";
  } catch (const sim::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown parameter 'sigma'"), std::string::npos) << what;
    EXPECT_NE(what.find("sigma_m (m)"), std::string::npos) << what;
    EXPECT_NE(what.find("delay_s (s)"), std::string::npos) << what;
  }
  EXPECT_THROW(make("perturbed_oracle:sigma_m=abc"), sim::InputError);
  EXPECT_THROW(make("perturbed_oracle:dropout=1.5"), sim::InputError);
  EXPECT_THROW(make("perturbed_oracle:sigma_m"), sim::InputError);
  EXPECT_THROW(make("oracle:x=1"), sim::InputError);
  EXPECT_THROW(make("nonesuch"), sim::InputError);
  const TrackerSpec spec = parse_tracker_spec("perturbed_oracle:sigma_m=0.02,dropout=0.1");
  EXPECT_EQ(spec.name, "perturbed_oracle");
  EXPECT_EQ(spec.params.at("sigma_m"), "0.02");
  EXPECT_EQ(spec.params.at("dropout"), "0.1");
  EXPECT_THROW(parse_tracker_spec("perturbed_oracle:a=1,a=2"), sim::InputError);
}

}  // namespace
}  // namespace gaitbench::algorithms
