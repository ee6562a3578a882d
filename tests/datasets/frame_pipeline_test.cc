#include "datasets/frame_pipeline.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "same_files.h"
#include "sim/scene/scene_loader.h"
#include "sim/scene/scene_writer.h"
#include "test_dir.h"

namespace gaitbench::datasets {
namespace {

// frames.csv keeps submission order when salvaged rows pile up behind a frame still being
// finished (more of them than the pipeline's queue holds at first), on one worker and on three.
TEST(FramePipelineTest, RowsKeepSubmissionOrderWhateverTheQueueHolds) {
  const sim::Scene scene =
      sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/checks/kinect_wall.yaml");
  std::vector<std::string> salvaged;
  for (int i = 0; i < 40; ++i) salvaged.push_back("salvaged " + std::to_string(i));
  for (const int workers : {1, 3}) {
    SCOPED_TRACE(workers);
    gaitbench::testing::TestDir dir;
    sim::Simulator simulator(scene);
    DatasetWriter writer(dir / "seq", simulator, sim::scene_to_yaml(simulator.scene()));
    {
      FramePipeline pipeline(simulator, writer, workers, /*slots=*/2);
      simulator.render_clean_depth(0, 0, pipeline.acquire());
      pipeline.submit();
      for (const std::string& row : salvaged) pipeline.submit_salvaged(0, &row);
      simulator.render_clean_depth(0, 1, pipeline.acquire());
      pipeline.submit();
      pipeline.finish();
    }
    EXPECT_EQ(writer.frames_written(0), 42);
    writer.finish();
    std::ifstream csv(dir / "seq/sensors" / simulator.depth_sensors()[0].id / "frames.csv");
    std::vector<std::string> lines;
    for (std::string line; std::getline(csv, line);) lines.push_back(line);
    ASSERT_EQ(lines.size(), 43u);  // header, frame 0, the salvaged rows, frame 1
    EXPECT_EQ(lines[1].rfind("0,", 0), 0u) << lines[1];
    for (size_t i = 0; i < salvaged.size(); ++i) EXPECT_EQ(lines[2 + i], salvaged[i]);
    EXPECT_EQ(lines[42].rfind("1,", 0), 0u) << lines[42];
  }
}

// With every slot in flight the caller finishes queued frames itself (acquire, finish) instead of
// waiting: with one slot for two workers it does so for most frames, and the files are those of
// the inline pipeline, as they are with slots to spare.
TEST(FramePipelineTest, CallerFinishingFramesItselfWritesTheSameFiles) {
  const sim::Scene scene =
      sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/checks/kinect_wall.yaml");
  gaitbench::testing::TestDir dir;
  struct Config {
    int workers, slots;
    const char* name;
  };
  const Config configs[] = {{0, 0, "inline"}, {2, 1, "one_slot"}, {2, 4, "four_slots"}};
  for (const Config& config : configs) {
    sim::Simulator simulator(scene);
    DatasetWriter writer(dir / config.name, simulator, sim::scene_to_yaml(simulator.scene()));
    {
      FramePipeline pipeline(simulator, writer, config.workers, config.slots);
      for (int frame = 0; frame < 12; ++frame) {
        simulator.render_clean_depth(0, frame, pipeline.acquire());
        pipeline.submit();
      }
      pipeline.finish();
    }
    EXPECT_EQ(writer.frames_written(0), 12) << config.name;
    writer.finish();
  }
  gaitbench::testing::expect_same_files(dir / "inline", dir / "one_slot");
  gaitbench::testing::expect_same_files(dir / "inline", dir / "four_slots");
}

}  // namespace
}  // namespace gaitbench::datasets
