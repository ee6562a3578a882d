#pragma once
// A depth frame in two halves, so the sensor models can run off the rendering thread (the GL
// context is bound to the thread that made it): Simulator::render_clean_depth poses the scene and
// renders, on the Simulator's thread, into a CleanDepth; Simulator::apply_depth_model turns that
// into the DepthFrame (noise model, label copy, joint visibility) on any thread, with that
// thread's DepthModelState. The noise draws come from RandomStream(seed, sensor, frame), and no
// model state carries from one frame to the next (KinectV1State is scratch, TofSr4000State is
// fixed for the run), so frames can be finished in any order on any thread, byte for byte alike.

#include <cstddef>
#include <cstdint>

#include "sim/core/pose.h"
#include "sim/core/stamp.h"
#include "sim/motion/motion_model.h"
#include "sim/render/renderer.h"
#include "sim/sensors/kinect_projector_view.h"
#include "sim/sensors/kinect_v1.h"
#include "sim/sensors/tof_sr4000.h"

namespace gaitbench::sim {

// What render_clean_depth leaves for apply_depth_model. Buffers are reused across frames.
struct CleanDepth {
  size_t sensor = 0;  // index among the Simulator's depth sensors
  int64_t index = 0;  // frame
  Stamp stamp;
  Pose X_WC = Pose::Identity();  // the camera that was rendered
  MotionState state;             // the scene at the frame's time (ground truth, visibility)
  RenderOutput camera;           // the clean render from the sensor's render camera
  RenderOutput projector;        // Kinect shadows with render_projector_view: its view; else empty
};

// A thread's scratch for one depth sensor's model: reuse it for every frame that thread finishes
// of that sensor, and nothing is allocated once it has seen the resolution.
struct DepthModelState {
  KinectV1State kinect;
  ProjectorWarpScratch warp;  // Kinect shadows: the projector's view warped from the camera's
  DepthImageF projector;
  DepthImageF cropped_depth;  // the sensor's own columns of a render made wider for the warp
                              // (its labels are cropped straight into the DepthFrame)
  TofSr4000Frame tof;
  DepthImageF clean_native;  // time of flight: the clean depth at the sensor's own resolution
  LabelImage labels_native;  // (supersampled renders are sampled at each pixel's centre)
};

}  // namespace gaitbench::sim
