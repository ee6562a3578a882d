#include "datasets/dataset_info.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "datasets/generate.h"
#include "sim/core/errors.h"
#include "sim/scene/scene_loader.h"
#include "test_dir.h"

namespace gaitbench::datasets {
namespace {

namespace fs = std::filesystem;

fs::path make_dataset(const gaitbench::testing::TestDir& dir) {
  GenerateOptions options;
  options.out = dir / "seq";
  options.frames = 4;
  generate_dataset(
      sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/rollator_kinect_feet.yaml",
                      {"sensors.kinect_feet.noise=false"}),
      options);
  return options.out;
}

bool mentions(const DatasetInfo& info, const std::string& text) {
  for (const auto& p : info.problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(DatasetInfoTest, AWholeDatasetIsComplete) {
  gaitbench::testing::TestDir dir;
  const DatasetInfo info = inspect_dataset(make_dataset(dir));
  EXPECT_TRUE(info.complete) << info.report();
  EXPECT_EQ(info.scene, "rollator_kinect_feet");
  ASSERT_EQ(info.sensors.size(), 2u);  // the Kinect and the rear-wheel odometer
  EXPECT_EQ(info.sensors[0].frames, 4);
  EXPECT_EQ(info.sensors[0].type, "kinect_v1");
  EXPECT_EQ(info.sensors[1].type, "wheel_odometer");
}

TEST(DatasetInfoTest, DamageIsReportedNotCrashedOn) {
  gaitbench::testing::TestDir dir;
  const fs::path seq = make_dataset(dir);
  const fs::path depth = seq / "sensors/kinect_feet/depth";
  fs::remove(depth / "000001.png");
  fs::resize_file(depth / "000002.png", fs::file_size(depth / "000002.png") / 2);
  {
    // An edited CSV: a row loses a cell.
    std::ifstream in(seq / "gt/joints.csv");
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto second_row = s.find('\n', s.find('\n') + 1) + 1;
    s.erase(s.find(',', second_row),
            s.find(',', s.find(',', second_row) + 1) - s.find(',', second_row));
    std::ofstream(seq / "gt/joints.csv") << s;
  }
  const DatasetInfo info = inspect_dataset(seq);
  EXPECT_FALSE(info.complete);
  EXPECT_TRUE(mentions(info, "depth/000001.png: missing")) << info.report();
  EXPECT_TRUE(mentions(info, "depth/000002.png: damaged PNG")) << info.report();
  EXPECT_TRUE(mentions(info, "gt/joints.csv:3:")) << info.report();
}

// An edit that keeps the CSV's shape (one digit changed) is found by the manifest's checksums.
TEST(DatasetInfoTest, AnEditThatKeepsTheShapeIsFoundByTheChecksums) {
  gaitbench::testing::TestDir dir;
  const fs::path seq = make_dataset(dir);
  const auto manifest = [&] {
    std::ifstream in(seq / "manifest.json");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }();
  EXPECT_NE(manifest.find("\"gt/joints.csv\": \"crc32:"), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find(".png\": \"crc32"), std::string::npos);  // PNGs check themselves
  std::fstream csv(seq / "sensors/kinect_feet/frames.csv", std::ios::in | std::ios::out);
  std::string header;
  std::getline(csv, header);
  const auto row = csv.tellg();
  std::string line;
  std::getline(csv, line);
  const size_t digit =
      line.find_last_of("0123456789", line.find(",", line.find("depth/") + 17) + 4);
  csv.seekp(row + static_cast<std::streamoff>(digit));
  csv.put(line[digit] == '9' ? '8' : static_cast<char>(line[digit] + 1));
  csv.close();
  const DatasetInfo info = inspect_dataset(seq);
  EXPECT_FALSE(info.complete);
  EXPECT_TRUE(mentions(info, "sensors/kinect_feet/frames.csv: edited or damaged")) << info.report();
  EXPECT_EQ(info.problems.size(), 1u) << info.report();
}

TEST(DatasetInfoTest, QuickInspectionFindsMissingAndTruncatedFrames) {
  gaitbench::testing::TestDir dir;
  const fs::path seq = make_dataset(dir);
  const fs::path labels = seq / "sensors/kinect_feet/labels";
  fs::resize_file(labels / "000003.png", fs::file_size(labels / "000003.png") - 20);
  fs::remove(labels / "000000.png");
  InspectOptions quick;
  quick.decode_images = false;
  const DatasetInfo info = inspect_dataset(seq, quick);
  EXPECT_FALSE(info.complete);
  EXPECT_TRUE(mentions(info, "labels/000000.png: missing")) << info.report();
  EXPECT_TRUE(mentions(info, "labels/000003.png: damaged PNG")) << info.report();
}

// Files edited into shapes the writer never makes are reported, not crashed on.
TEST(DatasetInfoTest, NonsenseInTheManifestOrTheFrameListIsReported) {
  gaitbench::testing::TestDir dir;
  const fs::path seq = make_dataset(dir);
  std::ofstream(seq / "manifest.json") << R"({"scene": 7, "frames": {"kinect_feet": "many"},
                                              "checksums": [1], "complete": "yes"})";
  std::ofstream(seq / "sensors/kinect_feet/frames.csv") << "frame\n0\n1\n";
  const DatasetInfo info = inspect_dataset(seq);
  EXPECT_FALSE(info.complete);
  EXPECT_TRUE(mentions(info, "manifest.json: unreadable")) << info.report();
  EXPECT_TRUE(mentions(info, "a row without a file name")) << info.report();
  std::ofstream(seq / "manifest.json") << "[]";
  EXPECT_FALSE(inspect_dataset(seq).complete);
}

TEST(DatasetInfoTest, AnUnfinishedSequenceIsNotComplete) {
  gaitbench::testing::TestDir dir;
  const fs::path seq = make_dataset(dir);
  fs::remove(seq / "manifest.json");
  const DatasetInfo info = inspect_dataset(seq);
  EXPECT_FALSE(info.complete);
  EXPECT_TRUE(mentions(info, "manifest.json: missing"));
  EXPECT_THROW(inspect_dataset(dir / "nowhere"), sim::InputError);
  EXPECT_THROW(inspect_dataset(dir.path()), sim::InputError);  // a directory, not a dataset
}

}  // namespace
}  // namespace gaitbench::datasets
