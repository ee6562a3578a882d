#include "datasets/export/pcd_export.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "datasets/csv_file.h"
#include "datasets/dataset_format.h"
#include "datasets/dataset_reader.h"
#include "datasets/export/lzf.h"
#include "datasets/file_util.h"
#include "sim/core/errors.h"

namespace gaitbench::datasets {
namespace {

// The header PCL's PCDWriter gives a pcl::PointXYZL cloud (PCD v0.7: fields x y z as float,
// label as uint32, one each; the padding after z is not a field), organised, with identity
// viewpoint, for the binary_compressed data after it.
std::string pcd_xyzl_header(int width, int height) {
  const long long points = static_cast<long long>(width) * height;
  return "# .PCD v0.7 - Point Cloud Data file format\n"
         "VERSION 0.7\n"
         "FIELDS x y z label\n"
         "SIZE 4 4 4 4\n"
         "TYPE F F F U\n"
         "COUNT 1 1 1 1\n"
         "WIDTH " +
         std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) +
         "\nDATA binary_compressed\n";
}

}  // namespace

void export_pcd(const DatasetReader& reader, const std::filesystem::path& out,
                const ExportOptions& options, ExportSummary& summary) {
  const auto sensors = export_detail::image_sensors(reader, options, {}, "pcd");
  int64_t total = 0;
  std::vector<std::vector<FrameRecord>> all_frames;
  for (const SensorCalibration* s : sensors) {
    all_frames.push_back(reader.read_frames(s->id));
    total += static_cast<int64_t>(all_frames.back().size());
  }
  int64_t done = 0;
  sim::DepthImageMm depth;
  sim::LabelImage labels;
  for (size_t k = 0; k < sensors.size(); ++k) {
    const SensorCalibration& sensor = *sensors[k];
    summary.sensors.push_back(sensor.id);
    const std::filesystem::path dir = out / sensor.id;
    make_directories(dir);
    const int w = sensor.camera.width;
    const int h = sensor.camera.height;
    // The ray of every pixel (z = 1), once: undistortion iterates.
    std::vector<Eigen::Vector3f> rays(static_cast<size_t>(w) * static_cast<size_t>(h));
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        rays[static_cast<size_t>(v * w + u)] = sensor.camera.ray(u, v).cast<float>();
      }
    }
    // binary_compressed as PCL reads it: the points one plane per field (x..., y..., z...,
    // label...), LZF-compressed behind the compressed and raw sizes (uint32 each), into buffers
    // reused frame after frame.
    const std::string header = pcd_xyzl_header(w, h);
    const size_t n = rays.size();
    std::vector<char> planes(n * 16);
    std::vector<uint8_t> compressed(8 + lzf_max_compressed_size(planes.size()));
    LzfCompressor lzf;
    float* px = reinterpret_cast<float*>(planes.data());
    float* py = px + n;
    float* pz = py + n;
    uint32_t* plabel = reinterpret_cast<uint32_t*>(pz + n);
    CsvFile index(dir / kFramesFile, {"frame", "t_s", "file"});
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const FrameRecord& frame : all_frames[k]) {
      reader.read_depth(sensor.id, frame, depth);
      reader.read_labels(sensor.id, frame, labels);
      if (depth.width() != w || depth.height() != h || labels.width() != w ||
          labels.height() != h) {
        throw sim::InputError(reader.depth_path(sensor.id, frame).string() +
                              ": image size differs from intrinsics.json (" + std::to_string(w) +
                              "x" + std::to_string(h) + ")");
      }
      for (size_t i = 0; i < n; ++i) {
        const uint16_t mm = depth.data()[i];
        if (mm == 0) {
          px[i] = py[i] = pz[i] = nan;
        } else {
          const Eigen::Vector3f xyz = rays[i] * (static_cast<float>(mm) * 0.001f);
          px[i] = xyz.x();
          py[i] = xyz.y();
          pz[i] = xyz.z();
        }
        plabel[i] = labels.data()[i];
      }
      const auto raw_size = static_cast<uint32_t>(planes.size());
      const auto packed = static_cast<uint32_t>(
          lzf.compress(std::span(reinterpret_cast<const uint8_t*>(planes.data()), planes.size()),
                       std::span(compressed).subspan(8)));
      const std::string name = std::filesystem::path(frame.file).stem().string() + ".pcd";
      const std::filesystem::path path = dir / name;
      std::memcpy(compressed.data(), &packed, 4);
      std::memcpy(compressed.data() + 4, &raw_size, 4);
      const std::filesystem::path tmp = temporary_sibling(path);
      StdioFile file(std::fopen(tmp.c_str(), "wb"));
      if (!file)
        throw sim::RuntimeFailure(path.string() + ": cannot write: " + std::strerror(errno));
      if (std::fwrite(header.data(), 1, header.size(), file.get()) != header.size() ||
          std::fwrite(compressed.data(), 1, packed + 8, file.get()) != packed + 8) {
        file.reset();
        std::filesystem::remove(tmp);
        throw sim::RuntimeFailure(path.string() + ": cannot write: " + std::strerror(errno));
      }
      close_and_rename(std::move(file), tmp, path);
      export_detail::count_file(summary, path);
      index.integer(frame.index).text(frame.t.str()).text(name);
      index.end_row();
      ++summary.items;
      export_detail::progress(options, ++done, total);
    }
    index.close();
    export_detail::count_file(summary, dir / kFramesFile);
    summary.files.push_back(sensor.id + "/");
  }
}

}  // namespace gaitbench::datasets
