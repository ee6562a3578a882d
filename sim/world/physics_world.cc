#include "sim/world/physics_world.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/core/errors.h"
#include "sim/core/part_labels.h"
#include "sim/core/stamp.h"
#include "sim/motion/foot_contact.h"

namespace gaitbench::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Collision margin of every Bullet shape, m. Bullet keeps the outer size of boxes and cylinders
// and rounds their edges by it; the body proxies' spheres keep their radii.
constexpr double kMargin = 0.001;

// ---- Eigen <-> Bullet -------------------------------------------------------------------------

btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform to_bt(const Pose& X) {
  const Eigen::Matrix3d R = X.linear();
  return btTransform(
      btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
      to_bt(X.translation()));
}

// A frame whose +z runs along p0 -> p1, centred between them (make_tube's convention).
Pose tube_pose(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), p1 - p0);
  return make_pose(0.5 * (p0 + p1), q.toRotationMatrix());
}

// ---- Exact ray-primitive intersection ---------------------------------------------------------
// Every function takes the ray in the primitive's own frame with a unit direction d and reports
// where it enters the solid at 0 <= t <= t_max, with the outward normal; a solid that contains the
// origin is not hit.

// Real roots of a t^2 + b t + c = 0 (a != 0), ascending, without cancellation.
bool solve_quadratic(double a, double b, double c, double& t0, double& t1) {
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return false;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  if (q == 0.0) {  // b = 0 and c = 0
    t0 = t1 = 0.0;
    return true;
  }
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

// The half-space z <= 0.
bool hit_half_space(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double& t,
                    Eigen::Vector3d& n) {
  if (!(o.z() > 0.0 && d.z() < 0.0)) return false;
  const double tt = -o.z() / d.z();
  if (tt > t_max) return false;
  t = tt;
  n = Eigen::Vector3d::UnitZ();
  return true;
}

// The box |x| <= h (component-wise), by slabs.
bool hit_box(const Eigen::Vector3d& h, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
             double t_max, double& t, Eigen::Vector3d& n) {
  double t_in = -kInf;
  double t_out = kInf;
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (o[i] < -h[i] || o[i] > h[i]) return false;
      continue;
    }
    double t0 = (-h[i] - o[i]) / d[i];
    double t1 = (h[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) {
      t_in = t0;
      axis = i;
    }
    t_out = std::min(t_out, t1);
  }
  if (axis < 0 || t_in > t_out || t_in < 0.0 || t_in > t_max) return false;
  t = t_in;
  n = Eigen::Vector3d::Zero();
  n[axis] = d[axis] > 0.0 ? -1.0 : 1.0;
  return true;
}

// The closed cylinder x^2 + y^2 <= r^2, |z| <= half_length.
bool hit_cylinder(double r, double half_length, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                  double t_max, double& t, Eigen::Vector3d& n) {
  double t_in = -kInf;
  double t_out = kInf;
  bool through_side = false;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a == 0.0) {
    if (c > 0.0) return false;  // parallel to the axis, outside
  } else {
    const double b = 2.0 * (o.x() * d.x() + o.y() * d.y());
    if (!solve_quadratic(a, b, c, t_in, t_out)) return false;
    through_side = true;
  }
  if (d.z() == 0.0) {
    if (std::abs(o.z()) > half_length) return false;
  } else {
    double t0 = (-half_length - o.z()) / d.z();
    double t1 = (half_length - o.z()) / d.z();
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) {
      t_in = t0;
      through_side = false;
    }
    t_out = std::min(t_out, t1);
  }
  if (t_in > t_out || t_in < 0.0 || t_in > t_max) return false;
  t = t_in;
  if (through_side) {
    const Eigen::Vector3d p = o + t * d;
    n = Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
  } else {
    n = Eigen::Vector3d(0.0, 0.0, d.z() > 0.0 ? -1.0 : 1.0);
  }
  return true;
}

// Entry into the ball |x - c| <= r from outside it.
bool hit_sphere(const Eigen::Vector3d& c, double r, const Eigen::Vector3d& o,
                const Eigen::Vector3d& d, double& t) {
  const Eigen::Vector3d w = o - c;
  const double b = w.dot(d);
  const double cc = w.squaredNorm() - r * r;
  if (cc <= 0.0 || b >= 0.0) return false;  // inside, or moving away from it
  const double disc = b * b - cc;
  if (disc < 0.0) return false;
  t = cc / (-b + std::sqrt(disc));  // the nearer root, c / q form
  return true;
}

// The convex hull of two balls (a tapered capsule): the balls and the truncated cone between their
// tangency circles. Axis u from a to b, length L; the cone side is rho cos(phi) + s sin(phi) = r_a
// for axial coordinate s from a in [r_a sin(phi), L + r_b sin(phi)], sin(phi) = (r_a - r_b) / L.
struct RoundCone {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double ra = 0.0;
  double rb = 0.0;
  Eigen::Vector3d u = Eigen::Vector3d::UnitZ();
  double length = 0.0;
  double sin_phi = 0.0;
  double cos_phi = 1.0;
  int single_ball = -1;  // 0 or 1 when one ball contains the other: the hull is that ball

  RoundCone() = default;
  RoundCone(const Eigen::Vector3d& a_, double ra_, const Eigen::Vector3d& b_, double rb_)
      : a(a_), b(b_), ra(ra_), rb(rb_) {
    length = (b - a).norm();
    if (length <= std::abs(ra - rb)) {
      single_ball = ra >= rb ? 0 : 1;
      return;
    }
    u = (b - a) / length;
    sin_phi = (ra - rb) / length;
    cos_phi = std::sqrt(1.0 - sin_phi * sin_phi);
  }

  bool contains(const Eigen::Vector3d& x) const {
    if ((x - a).squaredNorm() <= ra * ra || (x - b).squaredNorm() <= rb * rb) return true;
    if (single_ball >= 0) return false;
    const Eigen::Vector3d w = x - a;
    const double s = w.dot(u);
    if (s < ra * sin_phi || s > length + rb * sin_phi) return false;
    const double rho = (w - s * u).norm();
    return rho * cos_phi + s * sin_phi <= ra;
  }

  // Entry through the cone side.
  bool hit_side(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t,
                Eigen::Vector3d& n) const {
    const Eigen::Vector3d w = o - a;
    const double s0 = w.dot(u);
    const double ds = d.dot(u);
    const double k = ra - sin_phi * s0;
    const double c2 = cos_phi * cos_phi;
    const double A = c2 - ds * ds;
    const double B = 2.0 * (c2 * (w.dot(d) - s0 * ds) + sin_phi * ds * k);
    const double C = c2 * (w.squaredNorm() - s0 * s0) - k * k;
    double roots[2];
    int count = 0;
    if (std::abs(A) < 1e-14) {
      if (B == 0.0) return false;
      roots[count++] = -C / B;
    } else if (solve_quadratic(A, B, C, roots[0], roots[1])) {
      count = 2;
    }
    for (int i = 0; i < count; ++i) {
      const double tt = roots[i];
      if (tt < 0.0) continue;
      const double s = s0 + tt * ds;
      if (s < ra * sin_phi || s > length + rb * sin_phi) continue;  // outside the band
      if (ra - sin_phi * s < 0.0) continue;                         // the other nappe
      const Eigen::Vector3d radial = w + tt * d - s * u;
      const double rho = radial.norm();
      if (rho == 0.0) continue;
      const Eigen::Vector3d normal = cos_phi * radial / rho + sin_phi * u;
      if (normal.dot(d) >= 0.0) continue;  // leaving
      t = tt;
      n = normal;
      return true;
    }
    return false;
  }

  bool hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double& t,
           Eigen::Vector3d& n) const {
    if (contains(o)) return false;
    double best = kInf;
    Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();
    double tt = 0.0;
    if (single_ball != 1 && hit_sphere(a, ra, o, d, tt) && tt < best) {
      best = tt;
      best_n = (o + tt * d - a) / ra;
    }
    if (single_ball != 0 && hit_sphere(b, rb, o, d, tt) && tt < best) {
      best = tt;
      best_n = (o + tt * d - b) / rb;
    }
    Eigen::Vector3d side_n;
    if (single_ball < 0 && hit_side(o, d, tt, side_n) && tt < best) {
      best = tt;
      best_n = side_n;
    }
    if (!(best <= t_max)) return false;
    t = best;
    n = best_n.normalized();
    return true;
  }
};

// The nearest front or back face of a triangle mesh along a ray, exact in double precision
// (Moller-Trumbore) over the triangles Bullet's BVH hands over.
struct NearestTriangle final : btTriangleCallback {
  Eigen::Vector3d o, d;
  double t_max = kInf;
  double best_t = kInf;
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();

  void processTriangle(btVector3* tri, int /*part*/, int /*index*/) override {
    const Eigen::Vector3d a(tri[0].x(), tri[0].y(), tri[0].z());
    const Eigen::Vector3d e1 = Eigen::Vector3d(tri[1].x(), tri[1].y(), tri[1].z()) - a;
    const Eigen::Vector3d e2 = Eigen::Vector3d(tri[2].x(), tri[2].y(), tri[2].z()) - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-18) return;  // parallel or degenerate
    const double inv = 1.0 / det;
    const Eigen::Vector3d w = o - a;
    const double bu = w.dot(p) * inv;
    if (bu < 0.0 || bu > 1.0) return;
    const Eigen::Vector3d q = w.cross(e1);
    const double bv = d.dot(q) * inv;
    if (bv < 0.0 || bu + bv > 1.0) return;
    const double t = e2.dot(q) * inv;
    if (t < 0.0 || t > t_max || t >= best_t) return;
    best_t = t;
    const Eigen::Vector3d n = e1.cross(e2).normalized();
    best_n = n.dot(d) > 0.0 ? Eigen::Vector3d(-n) : n;  // facing the ray
  }
};

enum class Shape : uint8_t { kHalfSpace, kBox, kCylinder, kRoundCone, kSphere, kTriangleMesh };

// One solid of an object, in the object's frame O.
struct Primitive {
  Shape shape = Shape::kBox;
  Pose X_PO = Pose::Identity();  // object frame into the primitive's frame (box, cylinder)
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box half extents; cylinder (r, r, half length)
  RoundCone cone;                                  // round cone, in the object frame
  double radius = 0.0;                             // sphere, centred on the object frame
  btBvhTriangleMeshShape* mesh = nullptr;          // triangle mesh, in the object frame

  bool hit(const Eigen::Vector3d& o_O, const Eigen::Vector3d& d_O, double t_max, double& t,
           Eigen::Vector3d& n_O) const {
    switch (shape) {
      case Shape::kHalfSpace:
        return hit_half_space(o_O, d_O, t_max, t, n_O);
      case Shape::kRoundCone:
        return cone.hit(o_O, d_O, t_max, t, n_O);
      case Shape::kSphere: {
        if (o_O.squaredNorm() <= radius * radius) return false;
        double tt = 0.0;
        if (!hit_sphere(Eigen::Vector3d::Zero(), radius, o_O, d_O, tt) || !(tt <= t_max))
          return false;
        t = tt;
        n_O = (o_O + tt * d_O) / radius;
        return true;
      }
      case Shape::kTriangleMesh: {
        NearestTriangle nearest;
        nearest.o = o_O;
        nearest.d = d_O;
        nearest.t_max = t_max;
        mesh->performRaycast(&nearest, to_bt(o_O), to_bt(o_O + t_max * d_O));
        if (!(nearest.best_t <= t_max)) return false;
        t = nearest.best_t;
        n_O = nearest.best_n;
        return true;
      }
      case Shape::kBox:
      case Shape::kCylinder: {
        const Eigen::Vector3d o = X_PO * o_O;
        const Eigen::Vector3d d = X_PO.linear() * d_O;
        Eigen::Vector3d n;
        const bool ok = shape == Shape::kBox ? hit_box(half, o, d, t_max, t, n)
                                             : hit_cylinder(half.x(), half.z(), o, d, t_max, t, n);
        if (ok) n_O = X_PO.linear().transpose() * n;
        return ok;
      }
    }
    return false;
  }
};

// Signed distance from x to the box |p| <= h (exact), and the outward direction of steepest
// increase.
double box_signed_distance(const Eigen::Vector3d& h, const Eigen::Vector3d& x,
                           Eigen::Vector3d& gradient) {
  const Eigen::Vector3d q = x.cwiseAbs() - h;
  if ((q.array() > 0.0).any()) {
    const Eigen::Vector3d outside = q.cwiseMax(0.0);
    const double dist = outside.norm();
    gradient = outside.cwiseProduct(x.cwiseSign()) / dist;
    return dist;
  }
  int axis = 0;
  q.maxCoeff(&axis);
  gradient = Eigen::Vector3d::Zero();
  gradient[axis] = x[axis] >= 0.0 ? 1.0 : -1.0;
  return q[axis];
}

void check_positive(double value, const char* field, double max) {
  if (!(value > 0.0 && value <= max)) {
    throw ParamError(field,
                     "must be in (0, " + std::to_string(max) + "], got " + std::to_string(value));
  }
}

void check_rigid(const Pose& X, const char* field) {
  const Eigen::Matrix3d R = X.linear();
  if (!X.matrix().allFinite() || !(R.transpose() * R).isIdentity(1e-9) || R.determinant() < 0.0) {
    throw ParamError(field, "must be a rigid transform (finite, orthonormal, right-handed)");
  }
}

// Support of a convex shape pair: the signed distance (< 0 = penetration depth, by EPA) and the
// point on B nearest to (or deepest inside) A.
double convex_distance(const btConvexShape& A, const btTransform& X_WA, const btConvexShape& B,
                       const btTransform& X_WB, btVector3& point_on_b) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&A, &B, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = X_WA;
  input.m_transformB = X_WB;
  btPointCollector result;
  gjk.getClosestPoints(input, result, nullptr);
  if (!result.m_hasResult) return kInf;
  point_on_b = result.m_pointInWorld;
  return result.m_distance;
}

bool aabb_overlap(const btVector3& min_a, const btVector3& max_a, const btVector3& min_b,
                  const btVector3& max_b, double slack) {
  for (int i = 0; i < 3; ++i) {
    if (min_a[i] > max_b[i] + slack || min_b[i] > max_a[i] + slack) return false;
  }
  return true;
}

bool is_hand(Segment s) { return s == Segment::kHandL || s == Segment::kHandR; }

}  // namespace

// ---- Parameters ---------------------------------------------------------------------------------

void TreadmillParams::validate() const {
  check_rigid(X_WT, "X_WT");
  check_positive(belt_length_m, "belt_length_m", 5.0);
  check_positive(belt_width_m, "belt_width_m", 2.0);
  check_positive(deck_height_m, "deck_height_m", 1.0);
}

void TableParams::validate() const {
  check_rigid(X_WT, "X_WT");
  check_positive(top_length_m, "top_length_m", 5.0);
  check_positive(top_width_m, "top_width_m", 5.0);
  check_positive(height_m, "height_m", 1.5);
  check_positive(top_thickness_m, "top_thickness_m", 0.2);
  if (!(top_thickness_m < height_m)) throw ParamError("top_thickness_m", "must be < height_m");
}

void ChairParams::validate() const {
  check_rigid(X_WC, "X_WC");
  check_positive(seat_width_m, "seat_width_m", 1.5);
  check_positive(seat_depth_m, "seat_depth_m", 1.5);
  check_positive(seat_height_m, "seat_height_m", 1.2);
  check_positive(seat_thickness_m, "seat_thickness_m", 0.3);
  if (!(seat_thickness_m < seat_height_m)) {
    throw ParamError("seat_thickness_m", "must be < seat_height_m");
  }
  if (!(backrest_height_m >= 0.0 && backrest_height_m <= 1.5)) {
    throw ParamError("backrest_height_m",
                     "must be in [0, 1.5], got " + std::to_string(backrest_height_m));
  }
  check_positive(backrest_thickness_m, "backrest_thickness_m", 0.3);
}

void PhysicsWorldParams::validate() const {
  if (rollator) rollator_params.validate();
  if (treadmill) treadmill->validate();
  if (table) table->validate();
  if (chair) chair->validate();
  if (!(contact_tolerance_m >= 0.0 && contact_tolerance_m <= 0.05)) {
    throw ParamError("contact_tolerance_m",
                     "must be in [0, 0.05], got " + std::to_string(contact_tolerance_m));
  }
  if (!(foot_contact_tolerance_m >= 0.0 && foot_contact_tolerance_m <= 0.05)) {
    throw ParamError("foot_contact_tolerance_m",
                     "must be in [0, 0.05], got " + std::to_string(foot_contact_tolerance_m));
  }
}

// ---- Geometry -----------------------------------------------------------------------------------

std::array<SegmentProxy, kSegmentCount> make_segment_proxies(const BodyModel& body) {
  using S = Segment;
  const SkeletonModel& sk = body.skeleton;
  const TrunkShape& trunk = body.trunk;
  auto length = [&sk](S s) { return sk.length_m[static_cast<size_t>(index(s))]; };
  auto radii = [&body](S s) { return body.radii[static_cast<size_t>(index(s))]; };
  std::array<SegmentProxy, kSegmentCount> out;
  auto proxy = [&out](S s) -> SegmentProxy& { return out[static_cast<size_t>(index(s))]; };
  auto chain = [](const ProxyBall& a, const ProxyBall& mid, const ProxyBall& b) {
    // The middle ball only where it bulges beyond the capsule of the end balls.
    const double l = (mid.p_S - a.p_S).norm() / std::max((b.p_S - a.p_S).norm(), 1e-12);
    SegmentProxy p;
    p.balls[0] = a;
    if (mid.r_m > a.r_m + l * (b.r_m - a.r_m) + 1e-9) {
      p.balls[1] = mid;
      p.balls[2] = b;
      p.count = 3;
    } else {
      p.balls[1] = b;
      p.count = 2;
    }
    return p;
  };
  // A limb hanging along -z from the proximal joint, widest at the share `at` of its length
  // (body_mesh.cc's limb stations), that widest section `back` behind the bone's line.
  auto limb = [&](S s, double at, double widest, double back = 0.0) {
    const SegmentRadii r = radii(s);
    const double len = length(s);
    proxy(s) =
        chain({Eigen::Vector3d::Zero(), r.proximal}, {Eigen::Vector3d(back, 0, -at * len), widest},
              {Eigen::Vector3d(0, 0, -len), r.distal});
  };
  for (const S s : {S::kThighL, S::kThighR}) limb(s, 0.18, radii(s).proximal);
  for (const S s : {S::kShankL, S::kShankR}) {
    limb(s, 0.33, radii(s).peak, -0.12 * radii(s).peak);  // the calf, to the back
  }
  for (const S s : {S::kUpperArmL, S::kUpperArmR}) limb(s, 0.3, 0.98 * radii(s).proximal);
  for (const S s : {S::kForearmL, S::kForearmR}) limb(s, 0.2, radii(s).peak);
  for (const S s : {S::kHandL, S::kHandR}) limb(s, 0.5, 0.0);  // wrist to knuckles

  // Pelvis: across the hips at their half-depth, as wide as the hips.
  {
    const double y = std::max(0.0, trunk.hip_half_width - trunk.hip_half_depth);
    proxy(S::kPelvis) = {{{{Eigen::Vector3d(0, -y, 0), trunk.hip_half_depth},
                           {Eigen::Vector3d(0, y, 0), trunk.hip_half_depth},
                           {}}},
                         2};
  }
  // Torso: waist, chest (at 0.68 of the length, body_mesh.cc) and neck, at their half-depths.
  {
    const double len = length(S::kTorso);
    proxy(S::kTorso) = chain({Eigen::Vector3d::Zero(), trunk.waist_half_depth},
                             {Eigen::Vector3d(0, 0, 0.68 * len), trunk.chest_half_depth},
                             {Eigen::Vector3d(0, 0, len), trunk.neck_radius});
  }
  // Head: from the neck at C7 to the head's sphere.
  proxy(S::kHead) = {
      {{{Eigen::Vector3d::Zero(), trunk.neck_radius},
        {sk.p_SJ[static_cast<size_t>(index(Joint::kHead))], radii(S::kHead).proximal},
        {}}},
      2};
  // Feet: the contact balls the gait generator and event detection use.
  const FootContactGeometry foot = foot_contact_geometry(body);
  for (const S s : {S::kFootL, S::kFootR}) {
    proxy(s) = {{{{foot.p_FHeelBall, foot.heel_radius}, {foot.p_FToeBall, foot.toe_radius}, {}}},
                2};
  }
  return out;
}

std::vector<RollatorTube> make_rollator_tubes(const RollatorParams& p) {
  return RollatorModel(p).tubes();  // validates
}

// ---- The world ----------------------------------------------------------------------------------

struct PhysicsWorld::Impl {
  struct Object {
    uint8_t label = label::kBackground;
    std::vector<Primitive> primitives;  // in the object frame O
    Pose X_WO = Pose::Identity();
    Pose X_OW = Pose::Identity();
    std::unique_ptr<btCollisionObject> bt;
  };
  struct Support {  // a box whose surface feet stand on (the treadmill deck)
    Pose X_BW = Pose::Identity();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    uint8_t label = label::kBackground;
  };

  PhysicsWorldParams params;
  const BodyModel* body = nullptr;
  std::vector<RollatorTube> tubes;
  std::array<SegmentProxy, kSegmentCount> proxies{};

  // Bullet; declared before the objects so it outlives them.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btCollisionWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<Object> objects;

  int rollator_object = -1;
  std::array<int, kSegmentCount> segment_object{};
  // Targets fixed to the rollator (object index, X_RO), moved with it by pose_rollator().
  std::vector<std::pair<int, Pose>> rollator_fixed;
  Pose X_WR_now = Pose::Identity();  // the rollator frame at the last update()
  // Triangle meshes' vertex and index arrays, which Bullet's mesh shapes reference.
  struct MeshData {
    std::vector<btScalar> vertices;
    std::vector<int> indices;
    std::unique_ptr<btTriangleIndexVertexArray> array;
  };
  std::vector<std::unique_ptr<MeshData>> meshes;
  std::vector<Support> supports;
  struct StaticBox {  // a static box as a Bullet shape, for body-box distances
    const btBoxShape* shape = nullptr;
    btTransform X_WB;
    std::pair<btVector3, btVector3> aabb;
    uint8_t label = label::kBackground;
  };
  std::vector<StaticBox> static_boxes;

  // The rollator's cylinders (children of its compound) and the segment proxies, as Bullet
  // shapes, with their current world transforms and bounds (refreshed by update()).
  std::vector<const btConvexShape*> tube_shapes;
  std::vector<btTransform> tube_X_RT;
  std::vector<btTransform> tube_X_WT;
  std::vector<std::pair<btVector3, btVector3>> tube_aabb;
  // Each segment's capsules (consecutive ball pairs) as Bullet shapes in the segment frame, all
  // in one list: segment s owns cones [cone_begin[s], cone_begin[s + 1]).
  std::vector<const btConvexShape*> cone_shapes;
  std::vector<std::pair<btVector3, btVector3>> cone_aabb;
  std::array<size_t, kSegmentCount + 1> cone_begin{};
  std::array<btTransform, kSegmentCount> segment_X_WS;
  Pose X_RW = Pose::Identity();

  Impl(const PhysicsWorldParams& p, const BodyModel* b) : params(p), body(b) {
    params.validate();
    if (params.subject && body == nullptr) {
      throw std::invalid_argument("PhysicsWorld: params.subject needs a BodyModel");
    }
    btDefaultCollisionConstructionInfo info;
    // Bullet's pools serve its dispatcher, which the queries here do not use: keep them small.
    info.m_defaultMaxPersistentManifoldPoolSize = 16;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 16;
    config = std::make_unique<btDefaultCollisionConfiguration>(info);
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    world = std::make_unique<btCollisionWorld>(dispatcher.get(), broadphase.get(), config.get());
    segment_object.fill(-1);

    if (params.floor) {
      auto& shape = own(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
      Primitive floor;
      floor.shape = Shape::kHalfSpace;
      add_object(label::kFloor, {floor}, shape, Pose::Identity(), false);
    }
    if (params.treadmill) {
      const TreadmillParams& t = *params.treadmill;
      const Eigen::Vector3d size(t.belt_length_m, t.belt_width_m, t.deck_height_m);
      const Pose X_WB = t.X_WT * Pose(Eigen::Translation3d(0, 0, 0.5 * t.deck_height_m));
      add_static_box(X_WB, size, label::kTreadmill);
      supports.push_back({X_WB.inverse(), 0.5 * size, label::kTreadmill});
    }
    if (params.table) {
      const TableParams& t = *params.table;
      add_static_box(
          t.X_WT * Pose(Eigen::Translation3d(0, 0, t.height_m - 0.5 * t.top_thickness_m)),
          {t.top_length_m, t.top_width_m, t.top_thickness_m}, label::kTable);
    }
    if (params.chair) {
      const ChairParams& c = *params.chair;
      add_static_box(
          c.X_WC * Pose(Eigen::Translation3d(0, 0, c.seat_height_m - 0.5 * c.seat_thickness_m)),
          {c.seat_depth_m, c.seat_width_m, c.seat_thickness_m}, label::kChair);
      if (c.backrest_height_m > 0.0) {
        add_static_box(
            c.X_WC * Pose(Eigen::Translation3d(-0.5 * c.seat_depth_m + 0.5 * c.backrest_thickness_m,
                                               0, c.seat_height_m + 0.5 * c.backrest_height_m)),
            {c.backrest_thickness_m, c.seat_width_m, c.backrest_height_m}, label::kChair);
      }
    }
    if (params.rollator) build_rollator();
    if (params.subject) build_body();
  }

  ~Impl() {
    for (Object& o : objects) world->removeCollisionObject(o.bt.get());
  }

  template <typename T>
  T& own(std::unique_ptr<T> shape) {
    T& ref = *shape;
    shapes.push_back(std::move(shape));
    return ref;
  }

  int add_object(uint8_t label, std::vector<Primitive> primitives, btCollisionShape& shape,
                 const Pose& X_WO, bool moving) {
    Object o;
    o.label = label;
    o.primitives = std::move(primitives);
    o.X_WO = X_WO;
    o.X_OW = X_WO.inverse();
    o.bt = std::make_unique<btCollisionObject>();
    o.bt->setCollisionShape(&shape);
    o.bt->setWorldTransform(to_bt(X_WO));
    o.bt->setCollisionFlags(moving ? btCollisionObject::CF_KINEMATIC_OBJECT
                                   : btCollisionObject::CF_STATIC_OBJECT);
    o.bt->setActivationState(DISABLE_DEACTIVATION);
    const int index = static_cast<int>(objects.size());
    o.bt->setUserIndex(index);
    // The broadphase serves the ray queries only; contacts are queried pair by pair, so no object
    // pairs with another (filter mask 0) and Bullet keeps no pair cache.
    world->addCollisionObject(o.bt.get(), btBroadphaseProxy::DefaultFilter, 0);
    objects.push_back(std::move(o));
    return index;
  }

  void add_static_box(const Pose& X_AB, const Eigen::Vector3d& size, uint8_t label,
                      bool on_rollator = false) {
    if (!(size.array() > 0.0).all() || !size.allFinite()) {
      throw ParamError("size_m", "box edges must be > 0");
    }
    auto& shape = own(std::make_unique<btBoxShape>(to_bt(0.5 * size)));
    shape.setMargin(std::min(kMargin, 0.25 * size.minCoeff()));
    Primitive box;
    box.shape = Shape::kBox;
    box.half = 0.5 * size;
    add_target(label, box, shape, X_AB, on_rollator);
    if (!on_rollator) {  // for body-box distances (furniture, the treadmill deck, box targets)
      StaticBox sb;
      sb.shape = &shape;
      sb.X_WB = to_bt(X_AB);
      shape.getAabb(sb.X_WB, sb.aabb.first, sb.aabb.second);
      sb.label = label;
      static_boxes.push_back(sb);
    }
  }

  void add_sphere(const Pose& X_AS, double radius, uint8_t label, bool on_rollator) {
    if (!(radius > 0.0) || !std::isfinite(radius)) throw ParamError("radius_m", "must be > 0");
    auto& shape = own(std::make_unique<btSphereShape>(radius));
    Primitive sphere;
    sphere.shape = Shape::kSphere;
    sphere.radius = radius;
    add_target(label, sphere, shape, X_AS, on_rollator);
  }

  void add_mesh(const Pose& X_AM, const TriangleMesh& mesh, uint8_t label, bool on_rollator) {
    if (mesh.triangle_count() == 0) throw ParamError("mesh", "has no triangles");
    auto data = std::make_unique<MeshData>();
    data->vertices.reserve(3 * mesh.vertex_count());
    for (const Eigen::Vector3f& p : mesh.positions) {
      for (int i = 0; i < 3; ++i) data->vertices.push_back(static_cast<btScalar>(p[i]));
    }
    data->indices.assign(mesh.indices.begin(), mesh.indices.end());
    data->array = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangle_count()), data->indices.data(), 3 * sizeof(int),
        static_cast<int>(mesh.vertex_count()), data->vertices.data(), 3 * sizeof(btScalar));
    auto& shape = own(std::make_unique<btBvhTriangleMeshShape>(data->array.get(), true));
    meshes.push_back(std::move(data));
    Primitive prim;
    prim.shape = Shape::kTriangleMesh;
    prim.mesh = &shape;
    add_target(label, prim, shape, X_AM, on_rollator);
  }

  // A static target in the world (X_AO = X_WO), or fixed to the rollator (X_AO = X_RO).
  void add_target(uint8_t label, const Primitive& prim, btCollisionShape& shape, const Pose& X_AO,
                  bool on_rollator) {
    check_rigid(X_AO, "X_AO");
    const Pose X_WO = on_rollator ? X_WR_now * X_AO : X_AO;
    const int index = add_object(label, {prim}, shape, X_WO, on_rollator);
    if (on_rollator) rollator_fixed.emplace_back(index, X_AO);
  }

  void build_rollator() {
    tubes = make_rollator_tubes(params.rollator_params);
    auto& compound = own(std::make_unique<btCompoundShape>());
    std::vector<Primitive> primitives;
    for (const RollatorTube& t : tubes) {
      const double half_length = 0.5 * (t.p1_R - t.p0_R).norm();
      auto& cylinder =
          own(std::make_unique<btCylinderShapeZ>(btVector3(t.radius_m, t.radius_m, half_length)));
      cylinder.setMargin(std::min(kMargin, 0.25 * std::min(t.radius_m, half_length)));
      const Pose X_RT = tube_pose(t.p0_R, t.p1_R);
      compound.addChildShape(to_bt(X_RT), &cylinder);
      tube_shapes.push_back(&cylinder);
      tube_X_RT.push_back(to_bt(X_RT));
      Primitive prim;
      prim.shape = Shape::kCylinder;
      prim.X_PO = X_RT.inverse();
      prim.half = Eigen::Vector3d(t.radius_m, t.radius_m, half_length);
      primitives.push_back(prim);
    }
    tube_X_WT = tube_X_RT;
    tube_aabb.resize(tubes.size());
    rollator_object =
        add_object(label::kRollator, std::move(primitives), compound, Pose::Identity(), true);
    pose_rollator(Pose::Identity());
  }

  void build_body() {
    proxies = make_segment_proxies(*body);
    for (int s = 0; s < kSegmentCount; ++s) {
      const auto su = static_cast<size_t>(s);
      const SegmentProxy& px = proxies[su];
      cone_begin[su] = cone_shapes.size();
      // One compound per segment, its children the capsules of consecutive balls.
      auto& compound = own(std::make_unique<btCompoundShape>());
      std::vector<Primitive> primitives;
      for (int k = 0; k + 1 < px.count; ++k) {
        const ProxyBall& a = px.balls[static_cast<size_t>(k)];
        const ProxyBall& b = px.balls[static_cast<size_t>(k) + 1];
        const btVector3 centres[2] = {to_bt(a.p_S), to_bt(b.p_S)};
        const btScalar radii[2] = {a.r_m, b.r_m};
        auto& cone = own(std::make_unique<btMultiSphereShape>(centres, radii, 2));
        cone.setMargin(std::min(kMargin, 0.5 * std::min(a.r_m, b.r_m)));
        btTransform identity;
        identity.setIdentity();
        compound.addChildShape(identity, &cone);
        cone_shapes.push_back(&cone);
        Primitive prim;
        prim.shape = Shape::kRoundCone;
        prim.cone = RoundCone(a.p_S, a.r_m, b.p_S, b.r_m);
        primitives.push_back(prim);
      }
      segment_object[su] = add_object(segment_label(static_cast<Segment>(s)), std::move(primitives),
                                      compound, Pose::Identity(), true);
      segment_X_WS[su].setIdentity();
    }
    cone_begin[static_cast<size_t>(kSegmentCount)] = cone_shapes.size();
    cone_aabb.resize(cone_shapes.size());
    for (size_t c = 0; c < cone_shapes.size(); ++c) {
      cone_shapes[c]->getAabb(segment_X_WS[0], cone_aabb[c].first, cone_aabb[c].second);
    }
  }

  void move_object(int index, const Pose& X_WO, const btTransform& bt_X_WO) {
    Object& o = objects[static_cast<size_t>(index)];
    o.X_WO = X_WO;
    o.X_OW = X_WO.inverse(Eigen::Isometry);
    o.bt->setWorldTransform(bt_X_WO);
    world->updateSingleAabb(o.bt.get());
  }

  void pose_rollator(const Pose& X_WR) {
    const btTransform bt_X_WR = to_bt(X_WR);
    move_object(rollator_object, X_WR, bt_X_WR);
    X_RW = X_WR.inverse(Eigen::Isometry);
    for (size_t i = 0; i < tubes.size(); ++i) {
      tube_X_WT[i] = bt_X_WR * tube_X_RT[i];
      tube_shapes[i]->getAabb(tube_X_WT[i], tube_aabb[i].first, tube_aabb[i].second);
    }
  }

  void update(const MotionState& state) {
    if (rollator_object >= 0) pose_rollator(state.X_WR);
    // Targets fixed to the rollator frame move with it, whether or not a rollator is built there
    // (a sensor can ride the frame of an overground walk).
    X_WR_now = state.X_WR;
    for (const auto& [index, X_RO] : rollator_fixed) {
      const Pose X_WO = state.X_WR * X_RO;
      move_object(index, X_WO, to_bt(X_WO));
    }
    if (body == nullptr || !params.subject) return;
    for (int s = 0; s < kSegmentCount; ++s) {
      const auto su = static_cast<size_t>(s);
      const Pose& X_WS = state.body.X_WS[su];
      segment_X_WS[su] = to_bt(X_WS);
      move_object(segment_object[su], X_WS, segment_X_WS[su]);
      for (size_t c = cone_begin[su]; c < cone_begin[su + 1]; ++c) {
        cone_shapes[c]->getAabb(segment_X_WS[su], cone_aabb[c].first, cone_aabb[c].second);
      }
    }
  }

  // ---- Rays ----

  struct RayCallback final : btBroadphaseRayCallback {
    const Impl* impl = nullptr;
    Eigen::Vector3d o_W, d_W;
    double max_range = 0.0;
    double best_t = kInf;
    int best_object = -1;
    Eigen::Vector3d best_n_W = Eigen::Vector3d::UnitZ();

    bool process(const btBroadphaseProxy* proxy) override {
      const auto* bt = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      const int index = bt->getUserIndex();
      const Object& o = impl->objects[static_cast<size_t>(index)];
      const Eigen::Vector3d o_O = o.X_OW * o_W;
      const Eigen::Vector3d d_O = o.X_OW.linear() * d_W;
      for (const Primitive& p : o.primitives) {
        double t = 0.0;
        Eigen::Vector3d n_O;
        if (!p.hit(o_O, d_O, max_range, t, n_O)) continue;
        // Nearest first; ties go to the lower object index, whatever order the tree visits.
        if (t < best_t || (t == best_t && index < best_object)) {
          best_t = t;
          best_object = index;
          best_n_W = o.X_WO.linear() * n_O;
        }
      }
      return true;
    }
  };

  std::optional<RayHit> ray_cast(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& dir_W,
                                 double max_range) const {
    const double norm = dir_W.norm();
    if (!(max_range > 0.0) || !(norm > 0.0) || !origin_W.allFinite() || !std::isfinite(norm)) {
      return std::nullopt;
    }
    RayCallback cb;
    cb.impl = this;
    cb.o_W = origin_W;
    cb.d_W = dir_W / norm;
    cb.max_range = max_range;
    for (int i = 0; i < 3; ++i) {
      cb.m_rayDirectionInverse[i] = cb.d_W[i] == 0.0 ? BT_LARGE_FLOAT : 1.0 / cb.d_W[i];
      cb.m_signs[i] = cb.m_rayDirectionInverse[i] < 0.0 ? 1u : 0u;
    }
    cb.m_lambda_max = max_range;
    broadphase->rayTest(to_bt(origin_W), to_bt(origin_W + max_range * cb.d_W), cb);
    if (cb.best_object < 0) return std::nullopt;
    RayHit hit;
    hit.distance_m = cb.best_t;
    hit.p_W = origin_W + cb.best_t * cb.d_W;
    hit.n_W = cb.best_n_W.normalized();
    hit.label = objects[static_cast<size_t>(cb.best_object)].label;
    return hit;
  }

  // ---- Contacts ----

  // The deepest rollator tube segment s penetrates, if any (depth > tolerance).
  std::optional<BodyRollatorContact> segment_contact(int s) const {
    const auto su = static_cast<size_t>(s);
    const auto segment = static_cast<Segment>(s);
    const double tol = params.contact_tolerance_m;
    std::optional<BodyRollatorContact> deepest;
    for (size_t i = 0; i < tubes.size(); ++i) {
      if (params.hands_hold_handles && is_hand(segment) &&
          tubes[i].kind == RollatorPartKind::kHandle) {
        continue;
      }
      double depth = -kInf;
      btVector3 point(0, 0, 0);
      for (size_t c = cone_begin[su]; c < cone_begin[su + 1]; ++c) {
        if (!aabb_overlap(cone_aabb[c].first, cone_aabb[c].second, tube_aabb[i].first,
                          tube_aabb[i].second, 0.0)) {
          continue;
        }
        btVector3 p;
        const double d =
            -convex_distance(*cone_shapes[c], segment_X_WS[su], *tube_shapes[i], tube_X_WT[i], p);
        if (d > depth) {
          depth = d;
          point = p;
        }
      }
      if (!(depth > tol)) continue;
      if (!deepest || depth > deepest->depth_m) {
        BodyRollatorContact c;
        c.segment = segment;
        c.tube = static_cast<int>(i);
        c.depth_m = depth;
        c.p_W = to_eigen(point);
        c.p_R = X_RW * c.p_W;
        deepest = c;
      }
    }
    return deepest;
  }

  // Signed distance from segment s's proxy to the nearest static box labelled `label`.
  std::optional<BodyStaticContact> static_distance(int s, uint8_t label) const {
    const auto su = static_cast<size_t>(s);
    std::optional<BodyStaticContact> best;
    for (const StaticBox& box : static_boxes) {
      if (box.label != label) continue;
      for (size_t c = cone_begin[su]; c < cone_begin[su + 1]; ++c) {
        btVector3 p;
        const double d =
            convex_distance(*cone_shapes[c], segment_X_WS[su], *box.shape, box.X_WB, p);
        if (!best || d < best->distance_m) {
          best = BodyStaticContact{static_cast<Segment>(s), label, d, to_eigen(p)};
        }
      }
    }
    return best;
  }

  FootContact foot_contact(Side side) const {
    FootContact out;
    if (body == nullptr || !params.subject) return out;
    const Segment foot = side == Side::kLeft ? Segment::kFootL : Segment::kFootR;
    const auto fu = static_cast<size_t>(index(foot));
    const Pose& X_WF = objects[static_cast<size_t>(segment_object[fu])].X_WO;
    const SegmentProxy& px = proxies[fu];  // heel ball, toe ball
    const Eigen::Vector3d centres[2] = {X_WF * px.balls[0].p_S, X_WF * px.balls[1].p_S};
    const double radii[2] = {px.balls[0].r_m, px.balls[1].r_m};
    double clearance[2] = {kInf, kInf};
    Eigen::Vector3d point[2] = {centres[0], centres[1]};
    uint8_t label[2] = {label::kBackground, label::kBackground};
    for (int k = 0; k < 2; ++k) {
      // The lowest point of a hull of balls over a plane or a box face is on one of the balls.
      if (params.floor) {
        clearance[k] = centres[k].z() - radii[k];
        point[k] = centres[k] - radii[k] * Eigen::Vector3d::UnitZ();
        label[k] = label::kFloor;
      }
      for (const Support& sup : supports) {
        Eigen::Vector3d gradient_B;
        const double sd =
            box_signed_distance(sup.half, sup.X_BW * centres[k], gradient_B) - radii[k];
        if (sd < clearance[k]) {
          clearance[k] = sd;
          point[k] = centres[k] - radii[k] * (sup.X_BW.linear().transpose() * gradient_B);
          label[k] = sup.label;
        }
      }
    }
    out.heel_clearance_m = clearance[0];
    out.toe_clearance_m = clearance[1];
    out.heel_point_W = point[0];
    out.toe_point_W = point[1];
    const int lower = clearance[1] < clearance[0] ? 1 : 0;
    out.clearance_m = clearance[lower];
    out.support_label = label[lower];
    const double tol = params.foot_contact_tolerance_m;
    out.heel_contact = clearance[0] <= tol;
    out.toe_contact = clearance[1] <= tol;
    out.in_contact = out.heel_contact || out.toe_contact;
    return out;
  }
};

PhysicsWorld::PhysicsWorld(const PhysicsWorldParams& params, const BodyModel* body)
    : impl_(std::make_unique<Impl>(params, body)) {}

PhysicsWorld::~PhysicsWorld() = default;

const PhysicsWorldParams& PhysicsWorld::params() const { return impl_->params; }
bool PhysicsWorld::has_rollator() const { return impl_->rollator_object >= 0; }
bool PhysicsWorld::has_subject() const { return impl_->params.subject && impl_->body != nullptr; }
const std::vector<RollatorTube>& PhysicsWorld::rollator_tubes() const { return impl_->tubes; }
const std::array<SegmentProxy, kSegmentCount>& PhysicsWorld::segment_proxies() const {
  return impl_->proxies;
}

void PhysicsWorld::add_box(const Pose& X_AB, const Eigen::Vector3d& size_m, uint8_t label,
                           bool on_rollator) {
  impl_->add_static_box(X_AB, size_m, label, on_rollator);
}

void PhysicsWorld::add_sphere(const Pose& X_AS, double radius_m, uint8_t label, bool on_rollator) {
  impl_->add_sphere(X_AS, radius_m, label, on_rollator);
}

void PhysicsWorld::add_mesh(const Pose& X_AM, const TriangleMesh& mesh, uint8_t label,
                            bool on_rollator) {
  impl_->add_mesh(X_AM, mesh, label, on_rollator);
}

void PhysicsWorld::update(const MotionState& state) { impl_->update(state); }

std::optional<RayHit> PhysicsWorld::ray_cast(const Eigen::Vector3d& origin_W,
                                             const Eigen::Vector3d& direction_W,
                                             double max_range_m) const {
  return impl_->ray_cast(origin_W, direction_W, max_range_m);
}

std::optional<RayHit> PhysicsWorld::ray_cast(const Ray& ray) const {
  return impl_->ray_cast(ray.origin_W, ray.direction_W, ray.max_range_m);
}

void PhysicsWorld::ray_cast(std::span<const Ray> rays,
                            std::span<std::optional<RayHit>> hits) const {
  if (rays.size() != hits.size()) {
    throw std::invalid_argument("PhysicsWorld::ray_cast: rays and hits differ in size");
  }
  for (size_t i = 0; i < rays.size(); ++i) hits[i] = ray_cast(rays[i]);
}

void PhysicsWorld::body_rollator_contacts(std::vector<BodyRollatorContact>& out) const {
  out.clear();
  if (!has_subject() || !has_rollator()) return;
  for (int s = 0; s < kSegmentCount; ++s) {
    if (auto c = impl_->segment_contact(s)) out.push_back(*c);
  }
}

std::optional<BodyRollatorContact> PhysicsWorld::deepest_body_rollator_contact() const {
  std::optional<BodyRollatorContact> deepest;
  if (!has_subject() || !has_rollator()) return deepest;
  for (int s = 0; s < kSegmentCount; ++s) {
    const auto c = impl_->segment_contact(s);
    if (c && (!deepest || c->depth_m > deepest->depth_m)) deepest = c;
  }
  return deepest;
}

FootContact PhysicsWorld::foot_contact(Side side) const { return impl_->foot_contact(side); }

std::optional<BodyStaticContact> PhysicsWorld::body_static_distance(Segment segment,
                                                                    uint8_t label) const {
  if (!has_subject()) return std::nullopt;
  return impl_->static_distance(index(segment), label);
}

std::optional<BodyStaticContact> PhysicsWorld::deepest_body_static_contact(uint8_t label) const {
  std::optional<BodyStaticContact> deepest;
  if (!has_subject()) return deepest;
  for (int s = 0; s < kSegmentCount; ++s) {
    // Only pairs whose bounds meet can penetrate.
    const auto su = static_cast<size_t>(s);
    bool near = false;
    for (const auto& box : impl_->static_boxes) {
      if (box.label != label) continue;
      for (size_t c = impl_->cone_begin[su]; c < impl_->cone_begin[su + 1]; ++c) {
        near = near || aabb_overlap(impl_->cone_aabb[c].first, impl_->cone_aabb[c].second,
                                    box.aabb.first, box.aabb.second, 0.0);
      }
    }
    if (!near) continue;
    const auto c = impl_->static_distance(s, label);
    if (c && -c->distance_m > impl_->params.contact_tolerance_m &&
        (!deepest || c->distance_m < deepest->distance_m)) {
      deepest = c;
    }
  }
  return deepest;
}

std::optional<TimedBodyRollatorContact> find_first_body_rollator_contact(PhysicsWorld& world,
                                                                         const MotionModel& motion,
                                                                         double duration_s,
                                                                         double rate_hz) {
  if (!(rate_hz > 0.0)) throw ParamError("rate_hz", "must be > 0");
  if (!world.has_subject() || !world.has_rollator()) return std::nullopt;
  MotionState state;
  for (int64_t i = 0;; ++i) {
    const double t = Stamp::of_frame(i, rate_hz).seconds();
    if (!(t < duration_s)) break;
    motion.evaluate(t, state);
    world.update(state);
    if (auto c = world.deepest_body_rollator_contact()) return TimedBodyRollatorContact{i, t, *c};
  }
  return std::nullopt;
}

std::string describe(const TimedBodyRollatorContact& c, const PhysicsWorld& world) {
  const auto& tubes = world.rollator_tubes();
  const std::string tube = c.contact.tube >= 0 && static_cast<size_t>(c.contact.tube) < tubes.size()
                               ? tubes[static_cast<size_t>(c.contact.tube)].name
                               : std::string("the frame");
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "the subject walks into the rollator: %s enters %s by %.1f mm at t = %s s "
                "(x %.3f y %.3f z %.3f m in the rollator frame)",
                std::string(segment_name(c.contact.segment)).c_str(), tube.c_str(),
                c.contact.depth_m * 1000.0, Stamp::from_seconds(c.t_s).str().c_str(),
                c.contact.p_R.x(), c.contact.p_R.y(), c.contact.p_R.z());
  return buffer;
}

}  // namespace gaitbench::sim
