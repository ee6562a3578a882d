#include "algorithms/tracker_registry.h"

#include <gtest/gtest.h>

namespace gaitbench::algorithms {
namespace {

class NullTracker final : public Tracker {
 public:
  std::string name() const override { return "null"; }
  std::vector<SensorRequirement> required_sensors() const override { return {{"kinect_v1", 1}}; }
  void reset() override { frames_ = 0; }
  Estimate process(const FrameSet& frames) override {
    ++frames_;
    Estimate e;
    e.stamp = frames.stamp;
    return e;
  }
  int frames_ = 0;
};

TEST(TrackerRegistryTest, FindsWhatWasAddedAndRefusesDuplicates) {
  TrackerRegistry registry;
  register_builtin_trackers(registry);
  const size_t builtins = registry.trackers().size();
  registry.add({"null", "does nothing", false, {}, [](const TrackerParams&) {
                  return std::make_unique<NullTracker>();
                }});
  ASSERT_NE(registry.find("null"), nullptr);
  EXPECT_EQ(registry.trackers().size(), builtins + 1);
  EXPECT_EQ(registry.find("absent"), nullptr);
  EXPECT_THROW(registry.add({"null",
                             "again",
                             false,
                             {},
                             [](const TrackerParams&) { return std::make_unique<NullTracker>(); }}),
               std::invalid_argument);
  EXPECT_THROW(registry.add({"",
                             "nameless",
                             false,
                             {},
                             [](const TrackerParams&) { return std::make_unique<NullTracker>(); }}),
               std::invalid_argument);
  auto tracker = registry.find("null")->make({});
  FrameSet frames;
  frames.stamp = sim::Stamp::from_ns(5);
  EXPECT_EQ(tracker->process(frames).stamp.ns, 5);
}

}  // namespace
}  // namespace gaitbench::algorithms
