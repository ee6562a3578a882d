// `gaitbench export` and `generate --format webdataset` through the real program: exit codes,
// one-line errors, and what lands in the output directory.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../../datasets/test_dir.h"
#include "../run_gaitbench.h"

namespace gaitbench::bench {
namespace {

namespace fs = std::filesystem;
using gaitbench::testing::run;
using gaitbench::testing::slurp;
using gaitbench::testing::TestDir;
using Result = gaitbench::testing::CliResult;

TEST(ExportCommandTest, ExportsAndRefusesBadRequestsInOneLine) {
  TestDir dir;
  const std::string seq = (dir / "seq").string();
  ASSERT_EQ(
      run(dir, "generate rollator_kinect_feet --out " + seq + " --frames 4 --quiet").exit_code, 0);
  Result r = run(
      dir, "export " + seq + " --to webdataset --shard-size 300kB --out " + (dir / "wds").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("webdataset: 4 frames"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "wds/rollator_kinect_feet-000001.tar"));  // 300 kB: several
  EXPECT_TRUE(fs::exists(dir / "wds/export.json"));

  for (const std::string& bad :
       {"export " + seq + " --to ply --out " + (dir / "a").string(),
        "export " + seq + " --to pcd --sensor kinect_head --out " + (dir / "b").string(),
        "export " + (dir / "nowhere").string() + " --to bvh --out " + (dir / "c").string(),
        "export " + seq + " --to trc --out " + (dir / "wds").string()}) {
    r = run(dir, bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "a"));
  EXPECT_FALSE(fs::exists(dir / "b"));
}

TEST(ExportCommandTest, GenerateFormatWebDatasetWritesShards) {
  TestDir dir;
  const Result r = run(dir, "generate rollator_kinect_feet --frames 3 --format webdataset --out " +
                                (dir / "wds").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "wds/rollator_kinect_feet-000000.tar"));
  EXPECT_TRUE(fs::exists(dir / "wds/rollator_kinect_feet-shards.json"));
  EXPECT_FALSE(fs::exists(dir / "wds/.dataset"));
  EXPECT_EQ(run(dir, "generate rollator_kinect_feet --frames 3 --format tfrecord --out " +
                         (dir / "x").string())
                .exit_code,
            2);
}

// A webdataset run interrupted before its shard index (here: the staged dataset without its
// manifest, and a stray partial shard) is finished by --resume, byte for byte as an uninterrupted
// run; a finished one is left alone; without --resume an occupied --out is refused.
TEST(ExportCommandTest, GenerateFormatWebDatasetResumes) {
  TestDir dir;
  const std::string scene = "generate rollator_kinect_feet --frames 4 --quiet ";
  ASSERT_EQ(run(dir, scene + "--format webdataset --out " + (dir / "whole").string()).exit_code, 0);
  ASSERT_EQ(run(dir, scene + "--out " + (dir / "cut/.dataset").string()).exit_code, 0);
  fs::remove(dir / "cut/.dataset/manifest.json");
  std::ofstream(dir / "cut/rollator_kinect_feet-000000.tar") << "half a shard";
  EXPECT_EQ(run(dir, scene + "--format webdataset --out " + (dir / "cut").string()).exit_code, 2);
  ASSERT_EQ(
      run(dir, scene + "--format webdataset --resume --out " + (dir / "cut").string()).exit_code,
      0);
  EXPECT_FALSE(fs::exists(dir / "cut/.dataset"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "whole")) {
    names.push_back(e.path().filename().string());
    std::ifstream a(e.path(), std::ios::binary),
        b(dir / "cut" / e.path().filename(), std::ios::binary);
    const std::string bytes_a((std::istreambuf_iterator<char>(a)), {});
    const std::string bytes_b((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(bytes_a, bytes_b) << e.path().filename();
  }
  EXPECT_GE(names.size(), 3u);  // scene.yaml, a shard, the index
  const Result again =
      run(dir, "generate rollator_kinect_feet --frames 4 --format webdataset --resume --out " +
                   (dir / "cut").string());
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("already complete"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace gaitbench::bench
