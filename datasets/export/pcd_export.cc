#include "datasets/export/pcd_export.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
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
  pcl::PCDWriter writer;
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
    pcl::PointCloud<pcl::PointXYZL> cloud(static_cast<uint32_t>(w), static_cast<uint32_t>(h));
    cloud.is_dense = false;  // NaN where there is no reading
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
      for (size_t i = 0; i < rays.size(); ++i) {
        pcl::PointXYZL& p = cloud.points[i];
        const uint16_t mm = depth.data()[i];
        if (mm == 0) {
          p.x = p.y = p.z = nan;
        } else {
          const Eigen::Vector3f xyz = rays[i] * (static_cast<float>(mm) * 0.001f);
          p.x = xyz.x();
          p.y = xyz.y();
          p.z = xyz.z();
        }
        p.label = labels.data()[i];
      }
      const std::string name = std::filesystem::path(frame.file).stem().string() + ".pcd";
      const std::filesystem::path path = dir / name;
      const std::filesystem::path tmp = temporary_sibling(path);
      int status = -1;
      try {
        status = writer.writeBinaryCompressed(tmp.string(), cloud);
      } catch (const pcl::PCLException& e) {
        std::filesystem::remove(tmp);
        throw sim::RuntimeFailure(path.string() + ": cannot write: " + e.what());
      }
      std::error_code ec;
      if (status != 0) {
        std::filesystem::remove(tmp, ec);
        throw sim::RuntimeFailure(path.string() + ": cannot write (PCL)");
      }
      std::filesystem::rename(tmp, path, ec);
      if (ec) throw sim::RuntimeFailure(path.string() + ": cannot rename: " + ec.message());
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
