#pragma once
// The report's strip of depth frames: each StripFrame's depth image in a colour map (near warm,
// far cool, no reading black), embedded as a PNG data: URI, with the true and the estimated
// skeletons projected through the frame's camera and X_RC drawn over it as SVG.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bench/metrics/sequence.h"
#include "sim/core/image.h"

namespace gaitbench::bench {

// The depths the colour map spans, mm.
struct DepthRange {
  uint16_t lo_mm = 500;
  uint16_t hi_mm = 4000;
};
// The 1st to 99th percentile of the valid (non-zero) readings of all `frames`, so a few stray
// far readings do not wash the map out. The default range when there are none.
DepthRange strip_depth_range(const std::vector<StripFrame>& frames);

// The colour of a depth; 0 (no reading) is black.
sim::Rgb8 depth_colour(uint16_t mm, const DepthRange& range);

// `depth` in the colour map, shrunk by the integer `factor` (each output pixel the mean of the
// valid readings of its factor x factor block; none valid: no reading).
void colourize_depth(const sim::DepthImageMm& depth, const DepthRange& range, int factor,
                     sim::ColourImage& out);

std::string base64_encode(std::span<const uint8_t> bytes);  // RFC 4648, padded
// "data:image/png;base64,..." of an RGB image.
std::string png_data_uri(const sim::ColourImage& image);

// The strip's HTML: up to `max_frames` of run.strip (evenly spaced when there are more), each a
// <figure> holding <img class="depth"> and an <svg class="overlay"> skeleton, then a colour bar and
// a legend. `matched` is match_estimates(run). Empty string when the run has no strip frames.
std::string render_strip(const TrackerRun& run, const std::vector<const EstimateRow*>& matched,
                         int max_frames = 8);

}  // namespace gaitbench::bench
