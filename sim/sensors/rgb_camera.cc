#include "sim/sensors/rgb_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sim/core/errors.h"
#include "sim/core/part_labels.h"
#include "sim/core/simd_clones.h"

namespace gaitbench::sim {
namespace {

constexpr int kMaxCanvas = 8192;  // px, as the scene format's largest resolution

void require(bool ok, const char* field, const std::string& rule) {
  if (!ok) throw ParamError(field, rule);
}

// Palette by label id; see the header comment.
std::array<Rgb8, 256> make_palette() {
  std::array<Rgb8, 256> p;
  p.fill(Rgb8{128, 128, 128});
  p[label::kBackground] = RgbCamera::kBackground;
  const Rgb8 trousers_l{70, 84, 140}, trousers_r{48, 58, 108};
  const Rgb8 shirt_l{196, 78, 70}, shirt_r{156, 48, 44};
  const Rgb8 skin_l{228, 184, 152}, skin_r{206, 160, 130};
  const Rgb8 shoe_l{84, 62, 48}, shoe_r{52, 38, 30};
  const auto seg = [&p](int segment, Rgb8 c) {
    p[static_cast<size_t>(label::kFirstSegment + segment)] = c;
  };
  seg(0, Rgb8{58, 68, 120});    // pelvis
  seg(1, Rgb8{176, 60, 56});    // torso
  seg(2, Rgb8{222, 178, 146});  // head
  seg(3, shirt_l);              // upper arms
  seg(4, shirt_r);
  seg(5, skin_l);  // forearms
  seg(6, skin_r);
  seg(7, skin_l);  // hands
  seg(8, skin_r);
  seg(9, trousers_l);  // thighs
  seg(10, trousers_r);
  seg(11, trousers_l);  // shanks
  seg(12, trousers_r);
  seg(13, shoe_l);  // feet
  seg(14, shoe_r);
  p[label::kRollator] = Rgb8{172, 174, 184};
  p[label::kFloor] = Rgb8{138, 130, 118};
  p[label::kTreadmill] = Rgb8{52, 54, 60};
  p[label::kTable] = Rgb8{156, 114, 72};
  p[label::kChair] = Rgb8{92, 94, 106};
  p[label::kTarget] = Rgb8{236, 236, 236};
  return p;
}

const std::array<Rgb8, 256>& palette_table() {
  static const std::array<Rgb8, 256> kPalette = make_palette();
  return kPalette;
}

uint8_t scale(uint8_t c, float s) {
  return static_cast<uint8_t>(std::min(255.0f, static_cast<float>(c) * s + 0.5f));
}

// The smaller of the two one-sided steps to a valid neighbour (0 when there is none), so depth
// edges do not bend the normal. Written as selects, so that it vectorises.
GAITBENCH_SIMD_INLINE float one_sided_step(float z0, float a, float b) {
  const bool a_ok = a > 0.0f, b_ok = b > 0.0f;
  const float da = z0 - a, db = b - z0;
  const float nearer = std::abs(da) <= std::abs(db) ? da : db;
  const float either = a_ok ? da : (b_ok ? db : 0.0f);
  return a_ok && b_ok ? nearer : either;
}

// The headlight shading factor ambient + diffuse cos of a pixel at depth z0 > 0 with the steps z_u,
// z_v to its neighbours and ray (x, y, 1). With P = z (x, y, 1) and the surface's depth gradient
// g = (fx z_u, fy z_v) / z, the normal is n ~ (-g_u, -g_v, 1 + g_u x + g_v y) and n . (x, y, 1) = 1
// exactly, so the cosine is 1 / (|n| |ray|): one square root a pixel.
struct Shading {
  float fx, fy, ambient, diffuse;
};
GAITBENCH_SIMD_INLINE float shading_factor(const Shading& k, float z0, float z_u, float z_v,
                                           float x, float y) {
  const float gu = k.fx * z_u / z0;
  const float gv = k.fy * z_v / z0;
  const float nz = 1.0f + gu * x + gv * y;
  const float lambert = 1.0f / std::sqrt((gu * gu + gv * gv + nz * nz) * (x * x + y * y + 1.0f));
  return k.ambient + k.diffuse * lambert;
}

// shading_factor of the n pixels from z[0] on, which all have both neighbours in their row and
// the rows above and below (`stride` floats apart), branch-free so that it vectorises: scalar
// division and square root bounded the preview at 8 ns a pixel. Pixels without depth get a value
// that is not used. The same IEEE operations in every clone (the file has -ffp-contract=off).
GAITBENCH_SIMD_CLONES void interior_shading_factors(const Shading& k, const float* z, size_t stride,
                                                    const float* ray_x, float y, int n,
                                                    float* out) {
  const float* above = z - stride;
  const float* below = z + stride;
  for (int i = 0; i < n; ++i) {
    const float z0 = z[i];
    const float z_u = one_sided_step(z0, z[i - 1], z[i + 1]);
    const float z_v = one_sided_step(z0, above[i], below[i]);
    out[i] = shading_factor(k, z0, z_u, z_v, ray_x[i], y);
  }
}

}  // namespace

void RgbCameraParams::validate() const {
  require(width > 0 && width <= kMaxCanvas, "width", "must be in [1, 8192]");
  require(height > 0 && height <= kMaxCanvas, "height", "must be in [1, 8192]");
  require(hfov_rad > 0 && hfov_rad < deg_to_rad(170.0), "hfov_rad", "must be in (0, 170 deg)");
  if (fx_px) require(*fx_px > 0 && std::isfinite(*fx_px), "fx_px", "must be > 0");
  if (fy_px) require(*fy_px > 0 && std::isfinite(*fy_px), "fy_px", "must be > 0");
  if (cx_px) require(std::isfinite(*cx_px), "cx_px", "must be finite");
  if (cy_px) require(std::isfinite(*cy_px), "cy_px", "must be finite");
  const BrownDistortion& d = distortion;
  for (const double k : {d.k1, d.k2, d.p1, d.p2, d.k3}) {
    require(std::isfinite(k) && std::abs(k) <= 2.0, "distortion",
            "coefficients must be finite and within +-2");
  }
  require(rate_hz > 0 && rate_hz <= 1000, "rate_hz", "must be in (0, 1000]");
  require(ambient >= 0 && diffuse >= 0 && ambient + diffuse <= 2.0, "ambient",
          "ambient and diffuse must be >= 0 with a sum <= 2");
}

PinholeCamera RgbCameraParams::camera() const {
  PinholeCamera c = PinholeCamera::from_fov(width, height, hfov_rad, hfov_rad);
  c.fx = fx_px.value_or(0.5 * width / std::tan(0.5 * hfov_rad));
  c.fy = fy_px.value_or(c.fx);
  c.cx = cx_px.value_or(0.5 * width - 0.5);
  c.cy = cy_px.value_or(0.5 * height - 0.5);
  c.distortion = distortion;
  return c;
}

RgbCamera::RgbCamera(const RgbCameraParams& params)
    : params_(params), camera_(params.camera()), render_camera_(camera_) {
  params_.validate();
  camera_.validate();
  render_camera_.distortion = BrownDistortion{};
  if (!camera_.distortion.is_zero()) {
    // Undistorted canvas positions of every sensor pixel; the canvas is their bounding box.
    const int w = camera_.width;
    const int h = camera_.height;
    std::vector<float> cu(static_cast<size_t>(w) * static_cast<size_t>(h));
    std::vector<float> cv(cu.size());
    double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo, v_lo = u_lo, v_hi = -u_lo;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector3d ray = camera_.ray(u, v);
        const double x = camera_.fx * ray.x() + camera_.cx;
        const double y = camera_.fy * ray.y() + camera_.cy;
        const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
        cu[i] = static_cast<float>(x);
        cv[i] = static_cast<float>(y);
        u_lo = std::min(u_lo, x);
        u_hi = std::max(u_hi, x);
        v_lo = std::min(v_lo, y);
        v_hi = std::max(v_hi, y);
      }
    }
    if (!(u_hi - u_lo < kMaxCanvas - 3 && v_hi - v_lo < kMaxCanvas - 3)) {
      throw ParamError("distortion", "folds the image: its undistorted canvas exceeds 8192 px");
    }
    const int left = static_cast<int>(std::floor(u_lo)) - 1;
    const int top = static_cast<int>(std::floor(v_lo)) - 1;
    render_camera_.width = static_cast<int>(std::ceil(u_hi)) + 1 - left + 1;
    render_camera_.height = static_cast<int>(std::ceil(v_hi)) + 1 - top + 1;
    render_camera_.cx = camera_.cx - left;
    render_camera_.cy = camera_.cy - top;
    source_u_.resize(cu.size());
    source_v_.resize(cu.size());
    for (size_t i = 0; i < cu.size(); ++i) {
      source_u_[i] = static_cast<uint16_t>(std::lround(cu[i]) - left);
      source_v_[i] = static_cast<uint16_t>(std::lround(cv[i]) - top);
    }
  }
  ray_x_.resize(static_cast<size_t>(render_camera_.width));
  ray_y_.resize(static_cast<size_t>(render_camera_.height));
  for (int u = 0; u < render_camera_.width; ++u) {
    ray_x_[static_cast<size_t>(u)] =
        static_cast<float>((u - render_camera_.cx) / render_camera_.fx);
  }
  for (int v = 0; v < render_camera_.height; ++v) {
    ray_y_[static_cast<size_t>(v)] =
        static_cast<float>((v - render_camera_.cy) / render_camera_.fy);
  }
}

int64_t RgbCamera::frame_count(double duration_s) const {
  return static_cast<int64_t>(std::ceil(duration_s * params_.rate_hz - 1e-9));
}

Rgb8 RgbCamera::palette(uint8_t label) { return palette_table()[label]; }

void RgbCamera::check_canvas(const DepthImageF& depth_m, const LabelImage& labels) const {
  if (depth_m.width() != render_camera_.width || depth_m.height() != render_camera_.height ||
      labels.width() != render_camera_.width || labels.height() != render_camera_.height) {
    throw InputError("rgb_camera: the render must be " + std::to_string(render_camera_.width) +
                     "x" + std::to_string(render_camera_.height) + " (render_camera())");
  }
}

void RgbCamera::shade(const DepthImageF& depth_m, const LabelImage& labels,
                      ColourImage& out) const {
  check_canvas(depth_m, labels);
  const int w = camera_.width;
  const int h = camera_.height;
  const int cw = render_camera_.width;
  const int ch = render_camera_.height;
  if (out.width() != w || out.height() != h) out.resize(w, h);
  const float ambient = static_cast<float>(params_.ambient);
  const float diffuse = static_cast<float>(params_.diffuse);
  const float fx = static_cast<float>(render_camera_.fx);
  const float fy = static_cast<float>(render_camera_.fy);
  const float* z = depth_m.data();
  const uint8_t* label = labels.data();
  const std::array<Rgb8, 256>& palette_of = palette_table();
  const Shading k{fx, fy, ambient, diffuse};
  const auto colour_of = [&](size_t i, float s) {
    const Rgb8 base = palette_of[label[i]];
    return Rgb8{scale(base.r, s), scale(base.g, s), scale(base.b, s)};
  };
  // One canvas pixel, at the border or resampled through the distortion.
  const auto colour = [&](int u, int v) __attribute__((always_inline))->Rgb8 {
    const size_t i = static_cast<size_t>(v) * static_cast<size_t>(cw) + static_cast<size_t>(u);
    const float z0 = z[i];
    if (!(z0 > 0.0f)) return kBackground;
    const float z_u = one_sided_step(z0, u > 0 ? z[i - 1] : 0.0f, u + 1 < cw ? z[i + 1] : 0.0f);
    const float z_v = one_sided_step(z0, v > 0 ? z[i - static_cast<size_t>(cw)] : 0.0f,
                                     v + 1 < ch ? z[i + static_cast<size_t>(cw)] : 0.0f);
    return colour_of(i, shading_factor(k, z0, z_u, z_v, ray_x_[static_cast<size_t>(u)],
                                       ray_y_[static_cast<size_t>(v)]));
  };
  if (source_u_.empty() && (cw != w || ch != h || w < 3 || h < 3)) {
    for (int v = 0; v < h; ++v) {
      Rgb8* row = out.row(v);
      for (int u = 0; u < w; ++u) row[u] = colour(u, v);
    }
    return;
  }
  if (source_u_.empty()) {
    // The canvas is the image: the border pixel by pixel, the interior in vectorised chunks.
    constexpr int kChunk = 64;
    float factor[kChunk];
    const auto stride = static_cast<size_t>(cw);
    for (int v = 0; v < h; ++v) {
      Rgb8* row = out.row(v);
      if (v == 0 || v == h - 1) {
        for (int u = 0; u < w; ++u) row[u] = colour(u, v);
        continue;
      }
      row[0] = colour(0, v);
      row[w - 1] = colour(w - 1, v);
      const float y = ray_y_[static_cast<size_t>(v)];
      for (int u0 = 1; u0 < w - 1; u0 += kChunk) {
        const int n = std::min(kChunk, w - 1 - u0);
        const size_t first = static_cast<size_t>(v) * stride + static_cast<size_t>(u0);
        interior_shading_factors(k, z + first, stride, ray_x_.data() + u0, y, n, factor);
        for (int j = 0; j < n; ++j) {
          row[u0 + j] = z[first + j] > 0.0f ? colour_of(first + j, factor[j]) : kBackground;
        }
      }
    }
    return;
  }
  for (int v = 0; v < h; ++v) {
    Rgb8* row = out.row(v);
    const size_t first = static_cast<size_t>(v) * static_cast<size_t>(w);
    const uint16_t* su = source_u_.data() + first;
    const uint16_t* sv = source_v_.data() + first;
    for (int u = 0; u < w; ++u) row[u] = colour(su[u], sv[u]);
  }
}

void RgbCamera::resample_labels(const LabelImage& canvas, LabelImage& out) const {
  if (canvas.width() != render_camera_.width || canvas.height() != render_camera_.height) {
    throw InputError("rgb_camera: the label render must match render_camera()");
  }
  if (out.width() != camera_.width || out.height() != camera_.height) {
    out.resize(camera_.width, camera_.height);
  }
  if (source_u_.empty()) {
    std::copy(canvas.data(), canvas.data() + canvas.size(), out.data());
    return;
  }
  for (size_t i = 0; i < source_u_.size(); ++i) {
    out.data()[i] = canvas.at(source_u_[i], source_v_[i]);
  }
}

}  // namespace gaitbench::sim
