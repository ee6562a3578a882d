#pragma once
// Per-frame organised point clouds in PCL's PCD format, loadable with pcl::io::loadPCDFile:
// DIR2/<sensor>/NNNNNN.pcd, width x height points (x y z label: metres in the sensor's optical
// frame, x right, y down, z forward; the part label of the noise-free render), NaN where the
// sensor has no reading (is_dense false), binary_compressed. Points come from the depth image and
// the intrinsics (distortion undone), DIR2/<sensor>/frames.csv gives each file's time.

#include <filesystem>

#include "datasets/export/export.h"

namespace gaitbench::datasets {

void export_pcd(const DatasetReader& reader, const std::filesystem::path& out,
                const ExportOptions& options, ExportSummary& summary);

}  // namespace gaitbench::datasets
