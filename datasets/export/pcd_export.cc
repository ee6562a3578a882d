#include "datasets/export/pcd_export.h"

#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "datasets/csv_file.h"
#include "datasets/dataset_format.h"
#include "datasets/dataset_reader.h"
#include "datasets/file_util.h"
#include "sim/core/errors.h"

namespace gaitbench::datasets {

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
    // PCL gives the header (and the LZF compressor); the points are laid out as PCL's
    // binary_compressed has them, one plane per field (x..., y..., z..., label...), into buffers
    // reused frame after frame. PCL's own writer allocates and maps fresh buffers per file, four
    // times slower here.
    pcl::PointCloud<pcl::PointXYZL> shape(static_cast<uint32_t>(w), static_cast<uint32_t>(h));
    shape.is_dense = false;  // NaN where there is no reading
    const std::string header = pcl::PCDWriter::generateHeader(shape) + "DATA binary_compressed\n";
    const size_t n = rays.size();
    std::vector<char> planes(n * 16);
    std::vector<char> compressed(n * 16 * 3 / 2 + 8);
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
      const uint32_t packed = pcl::lzfCompress(planes.data(), raw_size, compressed.data() + 8,
                                               static_cast<uint32_t>(compressed.size() - 8));
      const std::string name = std::filesystem::path(frame.file).stem().string() + ".pcd";
      const std::filesystem::path path = dir / name;
      if (packed == 0) throw sim::RuntimeFailure(path.string() + ": LZF compression failed");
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
