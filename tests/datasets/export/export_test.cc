// Every exporter's output opened by what reads that format: fakenect replaying into a libfreenect
// program, PCL loading the clouds, libarchive (and tar) listing the shards, a BVH parse whose
// forward kinematics must land on the ground truth, OpenSim's TRC/MOT column layout.

#include "datasets/export/export.h"

#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "../test_dir.h"
#include "datasets/dataset_reader.h"
#include "datasets/export/rotation_angles.h"
#include "datasets/export/webdataset_export.h"
#include "datasets/generate.h"
#include "sim/core/errors.h"
#include "sim/core/units.h"
#include "sim/scene/scene_loader.h"
#include "sim/sensors/kinect_timing.h"
#include "sim/sensors/kinect_v1.h"

namespace gaitbench::datasets {
namespace {

namespace fs = std::filesystem;
using gaitbench::testing::TestDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  return cells;
}

sim::Scene shipped_scene() {
  return sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/rollator_kinect_feet.yaml");
}

// One real dataset for the whole suite: the shipped Kinect scene, 8 frames (0.27 s).
class ExportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::random_device entropy;  // only for a unique name
    root_ = new fs::path(fs::temp_directory_path() /
                         ("gaitbench_ExportTest_" + std::to_string(entropy())));
    fs::create_directories(*root_);
    GenerateOptions options;
    options.out = *root_ / "seq";
    options.frames = 8;
    generate_dataset(shipped_scene(), options);
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(*root_, ignored);
    delete root_;
    root_ = nullptr;
  }
  static fs::path dataset() { return *root_ / "seq"; }

  static fs::path* root_;
};
fs::path* ExportTest::root_ = nullptr;

TEST_F(ExportTest, FakenectRecordingReplaysIntoALibfreenectProgram) {
  TestDir dir;
  const fs::path rec = dir / "rec";
  const ExportSummary summary = export_dataset(dataset(), ExportFormat::kFakenect, rec);
  const DatasetReader reader(dataset());
  const std::vector<FrameRecord> frames = reader.read_frames("kinect_feet");
  EXPECT_EQ(summary.items, static_cast<int64_t>(frames.size()));

  // The recording as libfreenect's format has it.
  const std::vector<std::string> index = lines_of(slurp(rec / "INDEX.txt"));
  ASSERT_EQ(index.size(), 2 * frames.size());  // a frame, then an accelerometer snapshot
  const sim::KinectTimingParams timing;
  std::vector<uint32_t> ticks;
  for (size_t i = 0; i < frames.size(); ++i) {
    ticks.push_back(sim::kinect_device_ticks(timing, frames[i].t));
    char name[96];
    std::snprintf(name, sizeof(name), "d-%f-%u.pgm", frames[i].t.seconds(), ticks.back());
    EXPECT_EQ(index[2 * i], name);
    EXPECT_EQ(index[2 * i + 1].substr(0, 2), "a-");
    EXPECT_EQ(fs::file_size(rec / index[2 * i + 1]), 12u);  // freenect_raw_tilt_state
    const std::string pgm = slurp(rec / name);
    ASSERT_EQ(pgm.size(), 17u + 640u * 480u * 2u);
    EXPECT_EQ(pgm.substr(0, 17), "P5 640 480 65535\n");
  }

  // Replay through libfreenect_sync under the real fakenect.
  const fs::path received = dir / "received";
  fs::create_directories(received);
  const std::string command = std::string(GAITBENCH_FAKENECT) + " " + rec.string() + " " +
                              GAITBENCH_FAKENECT_REPLAY + " " + received.string() + " " +
                              std::to_string(frames.size()) + " " + std::to_string(ticks.back()) +
                              " >" + (dir / "replay.log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(dir / "replay.log");

  // Every frame arrives, stamped with its device ticks, with the raw disparity of the dataset's
  // depth by the Kinect model (2047 where there is none), and back in depth within the step.
  sim::DepthImageMm depth;
  int64_t with_depth = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const fs::path file = received / (std::to_string(ticks[i]) + ".raw");
    ASSERT_TRUE(fs::exists(file)) << "frame " << i << " not replayed; "
                                  << slurp(dir / "replay.log");
    const std::string bytes = slurp(file);
    ASSERT_EQ(bytes.size(), 640u * 480u * 2u);
    std::vector<uint16_t> raw(640 * 480);
    std::memcpy(raw.data(), bytes.data(), bytes.size());
    reader.read_depth("kinect_feet", frames[i], depth);
    for (size_t p = 0; p < raw.size(); ++p) {
      const uint16_t mm = depth.data()[p];
      ASSERT_EQ(raw[p], sim::kinect_raw_from_depth_mm(mm)) << "frame " << i << " pixel " << p;
      if (mm == 0) {
        ASSERT_EQ(raw[p], sim::kKinectRawNone);
        continue;
      }
      ++with_depth;
      const double z = mm * 1e-3;
      const double step = std::abs(sim::KinectRawFit::kA) * z * z / 2.0 + 1e-3;
      ASSERT_NEAR(sim::kinect_depth_from_raw(raw[p]), z, step);
    }
  }
  EXPECT_GT(with_depth, static_cast<int64_t>(frames.size()) * 640 * 480 / 2);
}

TEST(FakenectExportTest, AQuarterResolutionStreamIsDoubledTo640x480) {
  TestDir dir;
  GenerateOptions options;
  options.out = dir / "seq";
  options.frames = 2;
  generate_dataset(
      sim::load_scene(
          std::string(GAITBENCH_SOURCE_DIR) + "/scenes/rollator_kinect_feet.yaml",
          {"sensors.kinect_feet.resolution.0=320", "sensors.kinect_feet.resolution.1=240"}),
      options);
  export_dataset(options.out, ExportFormat::kFakenect, dir / "rec");
  const DatasetReader reader(options.out);
  const std::vector<FrameRecord> frames = reader.read_frames("kinect_feet");
  const std::vector<std::string> index = lines_of(slurp(dir / "rec/INDEX.txt"));
  ASSERT_EQ(index.size(), 2 * frames.size());
  sim::DepthImageMm depth;
  reader.read_depth("kinect_feet", frames[0], depth);
  ASSERT_EQ(depth.width(), 320);
  const std::string pgm = slurp(dir / "rec" / index[0]);
  ASSERT_EQ(pgm.size(), 17u + 640u * 480u * 2u);
  std::vector<uint16_t> raw(640 * 480);
  std::memcpy(raw.data(), pgm.data() + 17, raw.size() * 2);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      ASSERT_EQ(raw[static_cast<size_t>(v * 640 + u)],
                sim::kinect_raw_from_depth_mm(depth.at(u / 2, v / 2)))
          << u << "," << v;
    }
  }
}

TEST_F(ExportTest, PcdCloudsLoadWithPclOrganisedInTheSensorFrame) {
  TestDir dir;
  export_dataset(dataset(), ExportFormat::kPcd, dir / "pcd");
  const DatasetReader reader(dataset());
  const SensorCalibration& kinect = reader.sensor("kinect_feet");
  const std::vector<FrameRecord> frames = reader.read_frames("kinect_feet");
  sim::DepthImageMm depth;
  sim::LabelImage labels;
  for (const FrameRecord& frame : frames) {
    pcl::PointCloud<pcl::PointXYZL> cloud;
    const fs::path file = dir / "pcd/kinect_feet" / (fs::path(frame.file).stem().string() + ".pcd");
    ASSERT_EQ(pcl::io::loadPCDFile(file.string(), cloud), 0) << file;
    ASSERT_EQ(cloud.width, 640u);
    ASSERT_EQ(cloud.height, 480u);
    EXPECT_FALSE(cloud.is_dense);
    reader.read_depth("kinect_feet", frame, depth);
    reader.read_labels("kinect_feet", frame, labels);
    int seen_labels = 0;
    // Every point: the LZF stream is the exporter's own, PCL decompresses it.
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const pcl::PointXYZL& p = cloud.at(u, v);
        const uint16_t mm = depth.at(u, v);
        ASSERT_EQ(p.label, labels.at(u, v)) << u << "," << v;
        if (mm == 0) {
          ASSERT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z)) << u << "," << v;
          continue;
        }
        // z is the depth; x, y reproject onto the pixel.
        ASSERT_NEAR(p.z, mm * 1e-3, 1e-6);
        const auto uv = kinect.camera.project(Eigen::Vector3d(p.x, p.y, p.z));
        ASSERT_TRUE(uv.has_value());
        ASSERT_NEAR(uv->x(), u, 1e-3);
        ASSERT_NEAR(uv->y(), v, 1e-3);
        if (p.label >= 1 && p.label <= 15) ++seen_labels;
      }
    }
    EXPECT_GT(seen_labels, 1000);  // the legs are in view
  }
  const std::vector<std::string> times = lines_of(slurp(dir / "pcd/kinect_feet/frames.csv"));
  ASSERT_EQ(times.size(), frames.size() + 1);
  EXPECT_EQ(times[1], "0," + frames[0].t.str() + ",000000.pcd");
}

// A BVH file read back: the hierarchy, the channels and the motion.
struct Bvh {
  struct Node {
    std::string name;
    int parent = -1;
    Eigen::Vector3d offset;
    int channels = 0;
  };
  std::vector<Node> nodes;
  int frames = 0;
  double frame_time = 0;
  std::vector<std::vector<double>> motion;
};

Bvh parse_bvh(const std::string& text) {
  Bvh bvh;
  std::istringstream in(text);
  std::string token;
  std::vector<int> stack;
  int last = -1;
  bool end_site = false;
  in >> token;
  EXPECT_EQ(token, "HIERARCHY");
  while (in >> token && token != "MOTION") {
    if (token == "ROOT" || token == "JOINT") {
      Bvh::Node node;
      in >> node.name;
      node.parent = stack.empty() ? -1 : stack.back();
      bvh.nodes.push_back(node);
      last = static_cast<int>(bvh.nodes.size()) - 1;
    } else if (token == "End") {
      in >> token;  // Site
      end_site = true;
    } else if (token == "{") {
      stack.push_back(end_site ? -2 : last);
    } else if (token == "}") {
      if (stack.back() == -2) end_site = false;
      stack.pop_back();
    } else if (token == "OFFSET") {
      Eigen::Vector3d o;
      in >> o.x() >> o.y() >> o.z();
      if (!end_site) bvh.nodes[static_cast<size_t>(last)].offset = o;
    } else if (token == "CHANNELS") {
      in >> bvh.nodes[static_cast<size_t>(last)].channels;
      for (int c = 0; c < bvh.nodes[static_cast<size_t>(last)].channels; ++c) in >> token;
    }
  }
  in >> token >> bvh.frames >> token >> token >> bvh.frame_time;  // Frames: N Frame Time: dt
  int channels = 0;
  for (const auto& n : bvh.nodes) channels += n.channels;
  for (int f = 0; f < bvh.frames; ++f) {
    std::vector<double> row(static_cast<size_t>(channels));
    for (double& v : row) in >> v;
    bvh.motion.push_back(row);
  }
  return bvh;
}

Eigen::Matrix3d zxy_deg(double z, double x, double y) {
  return (Eigen::AngleAxisd(sim::deg_to_rad(z), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(sim::deg_to_rad(x), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(sim::deg_to_rad(y), Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

TEST_F(ExportTest, BvhParsesBackAndItsKinematicsLandOnTheGroundTruth) {
  TestDir dir;
  export_dataset(dataset(), ExportFormat::kBvh, dir / "bvh");
  const Bvh bvh = parse_bvh(slurp(dir / "bvh/rollator_kinect_feet.bvh"));
  const DatasetReader reader(dataset());
  const GroundTruth gt = reader.read_ground_truth();

  ASSERT_EQ(bvh.nodes.size(), 23u);
  int channels = 0;
  std::map<std::string, int> index;
  for (size_t i = 0; i < bvh.nodes.size(); ++i) {
    channels += bvh.nodes[i].channels;
    index[bvh.nodes[i].name] = static_cast<int>(i);
  }
  EXPECT_EQ(channels, 6 + 22 * 3);
  EXPECT_EQ(bvh.nodes[0].name, "pelvis");
  EXPECT_EQ(bvh.nodes[0].channels, 6);
  EXPECT_EQ(bvh.nodes[static_cast<size_t>(index.at("knee_l"))].parent, index.at("hip_l"));
  EXPECT_EQ(bvh.nodes[static_cast<size_t>(index.at("toe_r"))].parent, index.at("ankle_r"));
  EXPECT_EQ(bvh.frames, static_cast<int>(gt.size()));
  EXPECT_NEAR(bvh.frame_time, 0.01, 1e-9);

  // Forward kinematics of the file (centimetres, Y up) against gt/joints.csv (metres, Z up).
  const Eigen::Matrix3d P = bvh_axes();
  double worst = 0.0;
  for (size_t f = 0; f < gt.size(); ++f) {
    const std::vector<double>& m = bvh.motion[f];
    std::vector<Eigen::Matrix3d> R(bvh.nodes.size());
    std::vector<Eigen::Vector3d> p(bvh.nodes.size());
    size_t c = 0;
    for (size_t i = 0; i < bvh.nodes.size(); ++i) {
      const Bvh::Node& n = bvh.nodes[i];
      Eigen::Vector3d t = n.offset;
      if (n.channels == 6) {
        t = Eigen::Vector3d(m[c], m[c + 1], m[c + 2]);
        c += 3;
      }
      const Eigen::Matrix3d local = zxy_deg(m[c], m[c + 1], m[c + 2]);
      c += 3;
      if (n.parent < 0) {
        R[i] = local;
        p[i] = t;
      } else {
        const auto q = static_cast<size_t>(n.parent);
        R[i] = R[q] * local;
        p[i] = p[q] + R[q] * t;
      }
      const int joint = [&] {
        for (int j = 0; j < sim::kJointCount; ++j) {
          if (sim::joint_name(static_cast<sim::Joint>(j)) == n.name) return j;
        }
        return -1;
      }();
      ASSERT_GE(joint, 0) << n.name;
      const Eigen::Vector3d p_W = P.transpose() * p[i] / 100.0;
      worst = std::max(worst, (p_W - gt.p_WJ[f][static_cast<size_t>(joint)]).norm());
    }
  }
  EXPECT_LT(worst, 0.5e-3);  // offsets and angles are printed to 1e-4 cm and 1e-4 deg
}

TEST_F(ExportTest, TrcAndMotHaveOpenSimsLayoutAndGait2392Coordinates) {
  TestDir dir;
  export_dataset(dataset(), ExportFormat::kTrc, dir / "osim");
  const DatasetReader reader(dataset());
  const GroundTruth gt = reader.read_ground_truth();
  const Eigen::Matrix3d P = opensim_axes();

  const std::vector<std::string> trc = lines_of(slurp(dir / "osim/rollator_kinect_feet.trc"));
  ASSERT_GE(trc.size(), 6 + gt.size());
  EXPECT_EQ(trc[0], "PathFileType\t4\t(X/Y/Z)\trollator_kinect_feet.trc");
  const std::vector<std::string> keys = split(trc[1], '\t');
  const std::vector<std::string> values = split(trc[2], '\t');
  ASSERT_EQ(keys.size(), 8u);
  ASSERT_EQ(values.size(), 8u);
  EXPECT_EQ(keys[3], "NumMarkers");
  EXPECT_EQ(values[3], "24");
  EXPECT_EQ(values[4], "mm");
  EXPECT_EQ(std::stoul(values[2]), gt.size());
  const std::vector<std::string> markers = split(trc[3], '\t');
  EXPECT_EQ(markers[0], "Frame#");
  EXPECT_EQ(markers[2], "pelvis");
  EXPECT_EQ(markers[2 + 3 * 15], "ankle_l");  // every name heads three columns
  EXPECT_EQ(markers[2 + 3 * 23], "com");
  EXPECT_EQ(split(trc[4], '\t')[2 + 3 * 15], "X16");
  for (size_t r = 0; r < gt.size(); ++r) {
    const std::vector<std::string> row = split(trc[6 + r], '\t');
    ASSERT_EQ(row.size(), 2u + 3u * 24u);
    EXPECT_EQ(row[1], gt.t[r].str());
    const Eigen::Vector3d ankle =
        P * gt.p_WJ[r][static_cast<size_t>(sim::index(sim::Joint::kAnkleL))];
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(std::stod(row[static_cast<size_t>(2 + 3 * 15 + a)]), ankle[a] * 1000.0, 1e-3);
    }
  }
  // Y is up in OpenSim: the head is the highest marker.
  EXPECT_GT(std::stod(split(trc[6], '\t')[2 + 3 * 4 + 1]), 1500.0);

  const std::vector<std::string> mot = lines_of(slurp(dir / "osim/rollator_kinect_feet.mot"));
  size_t header_end = 0;
  while (header_end < mot.size() && mot[header_end] != "endheader") ++header_end;
  ASSERT_LT(header_end, mot.size());
  EXPECT_EQ(mot[1], "version=1");
  EXPECT_EQ(mot[2], "nRows=" + std::to_string(gt.size()));
  EXPECT_EQ(mot[4], "inDegrees=yes");
  const std::vector<std::string> columns = split(mot[header_end + 1], '\t');
  EXPECT_EQ(mot[3], "nColumns=" + std::to_string(columns.size()));
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < columns.size(); ++i) col[columns[i]] = i;
  for (const char* name : {"time",
                           "pelvis_tilt",
                           "pelvis_list",
                           "pelvis_rotation",
                           "pelvis_tx",
                           "pelvis_ty",
                           "pelvis_tz",
                           "hip_flexion_r",
                           "hip_adduction_r",
                           "hip_rotation_r",
                           "knee_angle_r",
                           "ankle_angle_r",
                           "subtalar_angle_r",
                           "mtp_angle_r",
                           "hip_flexion_l",
                           "knee_angle_l",
                           "ankle_angle_l",
                           "lumbar_extension",
                           "lumbar_bending",
                           "lumbar_rotation"}) {
    EXPECT_TRUE(col.count(name)) << name;
  }
  ASSERT_EQ(mot.size(), header_end + 2 + gt.size());
  auto angle = [&](size_t r, const char* name) {
    return sim::rad_to_deg(gt.angles[r][static_cast<size_t>(sim::angle_index(name))]);
  };
  for (size_t r = 0; r < gt.size(); ++r) {
    const std::vector<std::string> row = split(mot[header_end + 2 + r], '\t');
    ASSERT_EQ(row.size(), columns.size());
    auto value = [&](const char* name) { return std::stod(row[col.at(name)]); };
    EXPECT_NEAR(value("time"), gt.t[r].seconds(), 1e-9);
    EXPECT_NEAR(value("hip_flexion_r"), angle(r, "hip_flexion_r"), 1e-3);
    EXPECT_NEAR(value("knee_angle_l"), -angle(r, "knee_flexion_l"), 1e-3);  // flexion negative
    EXPECT_NEAR(value("ankle_angle_r"), angle(r, "ankle_dorsiflexion_r"), 1e-3);
    // The rollator rolls straight ahead, so the pelvis against the world is nearly its angles
    // against the rollator; gait2392 tilts posterior positive.
    EXPECT_NEAR(value("pelvis_tilt"), -angle(r, "pelvis_tilt"), 1.0);
    EXPECT_NEAR(value("pelvis_list"), angle(r, "pelvis_obliquity"), 1.0);
    EXPECT_NEAR(value("pelvis_ty"), gt.p_WJ[r][0].z(), 1e-6);
  }
}

// The names of the members of a tar, in order, through libarchive.
std::vector<std::pair<std::string, std::string>> read_tar(const fs::path& path) {
  std::vector<std::pair<std::string, std::string>> members;
  archive* a = archive_read_new();
  archive_read_support_format_tar(a);
  EXPECT_EQ(archive_read_open_filename(a, path.c_str(), 10240), ARCHIVE_OK) << path;
  archive_entry* entry = nullptr;
  while (archive_read_next_header(a, &entry) == ARCHIVE_OK) {
    std::string data(static_cast<size_t>(archive_entry_size(entry)), '\0');
    EXPECT_EQ(archive_read_data(a, data.data(), data.size()), static_cast<la_ssize_t>(data.size()));
    members.emplace_back(archive_entry_pathname(entry), std::move(data));
  }
  archive_read_free(a);
  return members;
}

TEST_F(ExportTest, WebDatasetShardsGroupEachFramesSampleAndStayUnderTheSize) {
  TestDir dir;
  ExportOptions options;
  options.shard_bytes = 700'000;  // a few frames a shard (a depth PNG is about 150 kB)
  export_dataset(dataset(), ExportFormat::kWebDataset, dir / "wds", options);
  const DatasetReader reader(dataset());
  const std::vector<FrameRecord> frames = reader.read_frames("kinect_feet");

  const auto index = nlohmann::json::parse(slurp(dir / "wds/rollator_kinect_feet-shards.json"));
  EXPECT_EQ(index["__kind__"], "wids-shard-index-v1");
  const auto& shards = index["shardlist"];
  ASSERT_GE(shards.size(), 2u);
  size_t sample = 0;
  for (size_t s = 0; s < shards.size(); ++s) {
    char name[64];
    std::snprintf(name, sizeof(name), "rollator_kinect_feet-%06zu.tar", s);
    ASSERT_EQ(shards[s]["url"], name);
    const fs::path path = dir / "wds" / name;
    EXPECT_EQ(shards[s]["filesize"].get<uintmax_t>(), fs::file_size(path));
    EXPECT_LE(fs::file_size(path), options.shard_bytes);
    const auto members = read_tar(path);
    ASSERT_EQ(members.size(), 3 * shards[s]["nsamples"].get<size_t>());
    // Grouped per sample: key.depth.png, key.labels.png, key.json.
    for (size_t m = 0; m < members.size(); m += 3, ++sample) {
      ASSERT_LT(sample, frames.size());
      const std::string key = fs::path(frames[sample].file).stem().string();
      EXPECT_EQ(members[m].first, key + ".depth.png");
      EXPECT_EQ(members[m + 1].first, key + ".labels.png");
      EXPECT_EQ(members[m + 2].first, key + ".json");
      EXPECT_TRUE(members[m].second == slurp(reader.depth_path("kinect_feet", frames[sample])));
      const auto gt = nlohmann::json::parse(members[m + 2].second);
      EXPECT_EQ(gt["frame"], frames[sample].index);
      EXPECT_EQ(gt["t_ns"], frames[sample].t.ns);
      EXPECT_NEAR(gt["joints_rollator_m"]["knee_l"][2].get<double>(), frames[sample].p_RJ[14].z(),
                  1e-9);
      EXPECT_EQ(gt["visible"]["toe_r"], frames[sample].visible[22] ? 1 : 0);
      EXPECT_TRUE(gt["angles_deg"].contains("knee_flexion_l"));
      EXPECT_EQ(gt["camera"]["width"], 640);
    }
  }
  EXPECT_EQ(sample, frames.size());

  // GNU tar reads the shards too.
  const std::string command = "tar -tf " + (dir / "wds/rollator_kinect_feet-000000.tar").string() +
                              " >" + (dir / "list").string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(lines_of(slurp(dir / "list"))[0], "000000.depth.png");
}

TEST(MultiSensorExportTest, KeysNameTheSensorAndFakenectWantsOneKinect) {
  TestDir dir;
  std::string yaml = slurp(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/rollator_kinect_feet.yaml");
  const auto at = yaml.find("targets:");
  ASSERT_NE(at, std::string::npos);
  yaml.insert(at,
              "  kinect_head:\n    type: kinect_v1\n    mount: rollator\n"
              "    xyz_m: [0.50, 0.0, 1.20]\n    rpy_deg: [0, 20, 180]\n"
              "    resolution: [320, 240]\n    rate_hz: 30\n");
  GenerateOptions options;
  options.out = dir / "seq";
  options.frames = 3;
  generate_dataset(sim::load_scene_from_string(yaml, "two_kinects.yaml"), options);

  try {
    export_dataset(options.out, ExportFormat::kFakenect, dir / "rec");
    ADD_FAILURE() << "expected an InputError";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kinect_feet, kinect_head"), std::string::npos)
        << e.what();
  }
  ExportOptions one;
  one.sensor = "kinect_head";
  EXPECT_EQ(export_dataset(options.out, ExportFormat::kFakenect, dir / "rec", one).sensors,
            std::vector<std::string>{"kinect_head"});

  const ExportSummary wds = export_dataset(options.out, ExportFormat::kWebDataset, dir / "wds");
  const auto members = read_tar(dir / "wds/rollator_kinect_feet-000000.tar");
  ASSERT_EQ(members.size(), 3u * static_cast<size_t>(wds.items));
  EXPECT_EQ(members.front().first, "kinect_feet/000000.depth.png");
  EXPECT_EQ(members.back().first.substr(0, 12), "kinect_head/");
  const ExportSummary pcd = export_dataset(options.out, ExportFormat::kPcd, dir / "pcd");
  EXPECT_TRUE(fs::exists(dir / "pcd/kinect_head/000000.pcd") ||
              fs::exists(dir / "pcd/kinect_head/000001.pcd"));
  pcl::PointCloud<pcl::PointXYZL> cloud;
  const auto head = DatasetReader(options.out).read_frames("kinect_head");
  ASSERT_FALSE(head.empty());
  ASSERT_EQ(
      pcl::io::loadPCDFile(
          (dir / "pcd/kinect_head" / (fs::path(head[0].file).stem().string() + ".pcd")).string(),
          cloud),
      0);
  EXPECT_EQ(cloud.width, 320u);
  EXPECT_EQ(pcd.sensors.size(), 2u);
}

TEST_F(ExportTest, GenerateWritesWebDatasetShardsAndNoStagingLeft) {
  TestDir dir;
  GenerateOptions options;
  options.out = dir / "wds";
  options.frames = 8;  // as the suite's dataset
  generate_webdataset(shipped_scene(), options, 1'000'000'000);
  EXPECT_FALSE(fs::exists(dir / "wds/.dataset"));
  EXPECT_TRUE(fs::exists(dir / "wds/scene.yaml"));
  const auto index = nlohmann::json::parse(slurp(dir / "wds/rollator_kinect_feet-shards.json"));
  ASSERT_EQ(index["shardlist"].size(), 1u);
  const auto members = read_tar(dir / "wds/rollator_kinect_feet-000000.tar");
  EXPECT_EQ(members.size(), 3 * index["shardlist"][0]["nsamples"].get<size_t>());
  // The same bytes as generating the directory format and exporting it.
  export_dataset(dataset(), ExportFormat::kWebDataset, dir / "exported");
  EXPECT_TRUE(slurp(dir / "wds/rollator_kinect_feet-000000.tar") ==
              slurp(dir / "exported/rollator_kinect_feet-000000.tar"));
  // A second run refuses the directory now holding shards.
  EXPECT_THROW(generate_webdataset(shipped_scene(), options, 1'000'000'000), sim::InputError);
}

TEST_F(ExportTest, BadRequestsAreInputErrorsAndAFailedExportLeavesNothing) {
  TestDir dir;
  // Not empty.
  fs::create_directories(dir / "full");
  std::ofstream(dir / "full/x") << "x";
  EXPECT_THROW(export_dataset(dataset(), ExportFormat::kBvh, dir / "full"), sim::InputError);
  EXPECT_TRUE(fs::exists(dir / "full/x"));
  // No such sensor, nothing created.
  ExportOptions options;
  options.sensor = "kinect_head";
  EXPECT_THROW(export_dataset(dataset(), ExportFormat::kPcd, dir / "none", options),
               sim::InputError);
  EXPECT_FALSE(fs::exists(dir / "none"));

  // A frame file missing half way: the export fails and removes what it wrote.
  const fs::path copy = dir / "damaged";
  fs::copy(dataset(), copy, fs::copy_options::recursive);
  const std::vector<FrameRecord> frames = DatasetReader(copy).read_frames("kinect_feet");
  fs::remove(copy / "sensors/kinect_feet" / frames[frames.size() / 2].file);
  try {
    export_dataset(copy, ExportFormat::kFakenect, dir / "rec");
    ADD_FAILURE() << "expected an InputError";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(frames[frames.size() / 2].file), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "rec"));
  fs::create_directories(dir / "empty");
  EXPECT_THROW(export_dataset(copy, ExportFormat::kWebDataset, dir / "empty"), sim::InputError);
  EXPECT_TRUE(fs::is_empty(dir / "empty"));

  // Formats that do not apply.
  EXPECT_FALSE(export_format_from_name("ply").has_value());
  EXPECT_EQ(export_format_from_name("webdataset"), ExportFormat::kWebDataset);
}

TEST(RotationAnglesTest, ZxyRoundTripsAndUnwraps) {
  for (const auto& [z, x, y] : {std::tuple{0.3, -0.2, 1.1}, {-2.9, 0.7, -3.0}, {1.0, 0.0, 0.0}}) {
    const Eigen::Matrix3d R = zxy_deg(sim::rad_to_deg(z), sim::rad_to_deg(x), sim::rad_to_deg(y));
    const Eigen::Vector3d a = euler_zxy(R);
    EXPECT_NEAR(a.x(), z, 1e-12);
    EXPECT_NEAR(a.y(), x, 1e-12);
    EXPECT_NEAR(a.z(), y, 1e-12);
  }
  EXPECT_NEAR(unwrap_angle(-3.1, 3.1), -3.1 + 2 * M_PI, 1e-12);
  EXPECT_NEAR(unwrap_angle(0.5, 0.4), 0.5, 1e-12);
  EXPECT_NEAR(bvh_axes().determinant(), 1.0, 1e-12);
  EXPECT_NEAR(opensim_axes().determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace gaitbench::datasets
