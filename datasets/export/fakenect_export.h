#pragma once
// A Kinect v1 stream as a libfreenect fakenect recording, so any program written against
// libfreenect replays the synthetic Kinect: `fakenect DIR2 program` (REFERENCES.md, "Formats
// worth speaking"). DIR2/INDEX.txt lists one file per frame, in time order; each frame is
// "d-<t_s>-<device ticks>.pgm": the header "P5 640 480 65535\n" and 640x480 native-endian uint16
// raw 11-bit disparity, 2047 = no reading.
//
// Depth (mm) goes back to raw disparity by the Kinect model's own relation
// (sim::kinect_raw_from_depth_mm), so the replay gives the raw values the simulated device would
// have sent, within the millimetre rounding of the dataset. The time in a name is the frame's t_s
// (fakenect paces playback by it); the device ticks are the 60 MHz counter's value at that time
// (sim::kinect_device_ticks). fakenect 0.5.3 replays only 640x480: a 320x240 stream is written
// with each pixel doubled, as the device's medium mode would show the same scene. Each frame is
// followed by an accelerometer snapshot "a-<t>-<ticks>.dump" (gravity in the sensor, as
// fakenect-record interleaves them), the last one a period after the last frame so that a
// program has time to take it before the replay ends. INDEX.txt is written last, so an
// interrupted export is not a replayable recording.

#include <filesystem>

#include "datasets/export/export.h"

namespace gaitbench::datasets {

void export_fakenect(const DatasetReader& reader, const std::filesystem::path& out,
                     const ExportOptions& options, ExportSummary& summary);

}  // namespace gaitbench::datasets
