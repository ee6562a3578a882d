#include "sim/sensors/rgb_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sim/core/errors.h"
#include "sim/core/part_labels.h"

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

uint8_t scale(uint8_t c, float s) {
  return static_cast<uint8_t>(std::min(255.0f, static_cast<float>(c) * s + 0.5f));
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
    source_.resize(cu.size());
    for (size_t i = 0; i < cu.size(); ++i) {
      const int u = static_cast<int>(std::lround(cu[i])) - left;
      const int v = static_cast<int>(std::lround(cv[i])) - top;
      source_[i] = v * render_camera_.width + u;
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

Rgb8 RgbCamera::palette(uint8_t label) {
  static const std::array<Rgb8, 256> kPalette = make_palette();
  return kPalette[label];
}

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
  const float* z = depth_m.data();
  // One canvas pixel's colour: the label's palette entry under a headlight.
  const auto colour = [&](int u, int v) -> Rgb8 {
    const size_t i = static_cast<size_t>(v) * static_cast<size_t>(cw) + static_cast<size_t>(u);
    const float z0 = z[i];
    if (!(z0 > 0.0f)) return kBackground;
    const Rgb8 base = palette(labels.data()[i]);
    const float x0 = ray_x_[static_cast<size_t>(u)];
    const float y0 = ray_y_[static_cast<size_t>(v)];
    // Tangents to the neighbour of smaller depth step on each axis (signed toward +u, +v).
    float tu[3] = {0, 0, 0}, tv[3] = {0, 0, 0};
    bool have_u = false, have_v = false;
    {
      const float zl = u > 0 ? z[i - 1] : 0.0f;
      const float zr = u + 1 < cw ? z[i + 1] : 0.0f;
      const bool l_ok = zl > 0.0f, r_ok = zr > 0.0f;
      if (l_ok || r_ok) {
        const bool use_r = r_ok && (!l_ok || std::abs(zr - z0) <= std::abs(zl - z0));
        const int un = use_r ? u + 1 : u - 1;
        const float zn = use_r ? zr : zl;
        const float s = use_r ? 1.0f : -1.0f;
        const float xn = ray_x_[static_cast<size_t>(un)];
        tu[0] = s * (zn * xn - z0 * x0);
        tu[1] = s * (zn - z0) * y0;
        tu[2] = s * (zn - z0);
        have_u = true;
      }
    }
    {
      const float zu = v > 0 ? z[i - static_cast<size_t>(cw)] : 0.0f;
      const float zd = v + 1 < ch ? z[i + static_cast<size_t>(cw)] : 0.0f;
      const bool u_ok = zu > 0.0f, d_ok = zd > 0.0f;
      if (u_ok || d_ok) {
        const bool use_d = d_ok && (!u_ok || std::abs(zd - z0) <= std::abs(zu - z0));
        const int vn = use_d ? v + 1 : v - 1;
        const float zn = use_d ? zd : zu;
        const float s = use_d ? 1.0f : -1.0f;
        const float yn = ray_y_[static_cast<size_t>(vn)];
        tv[0] = s * (zn - z0) * x0;
        tv[1] = s * (zn * yn - z0 * y0);
        tv[2] = s * (zn - z0);
        have_v = true;
      }
    }
    float lambert = 1.0f;
    if (have_u && have_v) {
      const float n0 = tu[1] * tv[2] - tu[2] * tv[1];
      const float n1 = tu[2] * tv[0] - tu[0] * tv[2];
      const float n2 = tu[0] * tv[1] - tu[1] * tv[0];
      const float nn = n0 * n0 + n1 * n1 + n2 * n2;
      const float rr = x0 * x0 + y0 * y0 + 1.0f;
      if (nn > 0.0f) lambert = std::abs(n0 * x0 + n1 * y0 + n2) / std::sqrt(nn * rr);
    }
    const float s = ambient + diffuse * lambert;
    return Rgb8{scale(base.r, s), scale(base.g, s), scale(base.b, s)};
  };
  if (source_.empty()) {
    for (int v = 0; v < h; ++v) {
      Rgb8* row = out.row(v);
      for (int u = 0; u < w; ++u) row[u] = colour(u, v);
    }
    return;
  }
  for (int v = 0; v < h; ++v) {
    Rgb8* row = out.row(v);
    const int32_t* src = source_.data() + static_cast<size_t>(v) * static_cast<size_t>(w);
    for (int u = 0; u < w; ++u) row[u] = colour(src[u] % cw, src[u] / cw);
  }
}

void RgbCamera::resample_labels(const LabelImage& canvas, LabelImage& out) const {
  if (canvas.width() != render_camera_.width || canvas.height() != render_camera_.height) {
    throw InputError("rgb_camera: the label render must match render_camera()");
  }
  if (out.width() != camera_.width || out.height() != camera_.height) {
    out.resize(camera_.width, camera_.height);
  }
  if (source_.empty()) {
    std::copy(canvas.data(), canvas.data() + canvas.size(), out.data());
    return;
  }
  for (size_t i = 0; i < source_.size(); ++i) {
    out.data()[i] = canvas.data()[static_cast<size_t>(source_[i])];
  }
}

}  // namespace gaitbench::sim
