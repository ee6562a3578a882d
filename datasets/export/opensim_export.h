#pragma once
// The ground truth for OpenSim: DIR2/<scene>.trc, the 23 joint centres and the centre of mass
// (com) as markers, millimetres; and DIR2/<scene>.mot, the coordinates of the gait2392 model in
// degrees (pelvis_tx/ty/tz in metres), one row per ground-truth sample. Both in OpenSim's axes:
// X forward, Y up, Z right.
//
// Coordinates from gt/angles.csv and gt/rollator.csv, recomposed in gait2392's rotation orders
// (its CustomJoints turn about Z, then X, then Y): pelvis_tilt/list/rotation from the pelvis in
// the world, lumbar_extension/bending/rotation from the torso in the pelvis (gaitbench's trunk
// angles are against the rollator). Signs follow the right-hand rule about OpenSim's axes, as in
// the model: pelvis_tilt + posterior, pelvis_list + left side up, pelvis_rotation + to the left,
// lumbar_extension + back, hip_flexion/adduction/rotation as gaitbench's (+ flexion, adduction,
// internal), knee_angle = -knee_flexion (gait2392 flexes the knee negative), ankle_angle =
// ankle_dorsiflexion. The synthetic foot is one rigid segment: subtalar_angle and mtp_angle are 0.

#include <filesystem>

#include "datasets/export/export.h"

namespace gaitbench::datasets {

void export_opensim(const DatasetReader& reader, const std::filesystem::path& out,
                    const ExportOptions& options, ExportSummary& summary);

}  // namespace gaitbench::datasets
