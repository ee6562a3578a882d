#pragma once
// The world in Bullet: the floor, static furniture (treadmill belt, table, chair, box targets), the
// rollator as one kinematic compound body and the subject's 15 segments as kinematic collision
// proxies, posed from the motion state every step. Queries: ray casts (IR rangers), body-rollator
// contacts (a scene whose subject walks into the frame is refused), foot-support contact (ground
// truth gait events).
//
// Bullet (double-precision build) holds the objects in a btCollisionWorld with a dbvt broadphase
// and does the convex geometry of the contact query (GJK, and EPA for penetration depth). Ray casts
// use the broadphase to find the candidate objects and then intersect the exact primitives
// analytically: Bullet's convex ray test is conservative advancement that stops short of curved
// surfaces (on the tubes and capsules here, measured 3 um mean and 17 um worst off the surface),
// while the tests and ground truth want the surface to double precision (1e-12 m). Foot-support
// clearance is analytic too (exact, smooth and signed, so event detection can find its roots).
// Bullet types stay behind the implementation: nothing here includes a Bullet header.
//
// Geometry: the floor is the plane z = 0 (unbounded). The rollator is built from RollatorParams
// exactly as RollatorModel::make_mesh builds its mesh (closed cylinders for tubes, grips and
// wheels; castors held straight ahead). Each body segment is a chain of balls in the segment frame
// (make_segment_proxies), following the surface mesh's stations: limbs hang along -z of their
// frame from the proximal joint's radius through their widest section (thigh top, calf, biceps,
// forearm belly) to the distal joint's; the foot is the heel ball and toe ball of
// sim/motion/foot_contact.h (so gait generation, events and the world agree on contact), narrower
// than the foot across the metatarsal heads; pelvis (across the hips), torso (waist, chest, neck)
// and head (neck to the head centre) are approximate, the pelvis and torso at their front-to-back
// half-depths, so a lean onto the handles is not overstated (they are wider than deep).
//
// Not thread-safe: one PhysicsWorld per thread (the Simulator uses one from its own thread).

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/body/anthropometry.h"
#include "sim/core/mesh.h"
#include "sim/core/pose.h"
#include "sim/motion/motion_model.h"
#include "sim/world/rollator.h"

namespace gaitbench::sim {

// A treadmill: its deck as one box from the floor up to the belt surface, labelled
// label::kTreadmill. Frame T on the floor under the belt centre, x along the belt (walking
// direction), z up.
struct TreadmillParams {
  Pose X_WT = Pose::Identity();  // the treadmill frame in the world
  double belt_length_m = 1.50;   // m (typical walking/running belt 1.4-1.6 m; assumption)
  double belt_width_m = 0.50;    // m (typical 0.45-0.55 m; assumption)
  double deck_height_m = 0.20;   // belt surface above the floor, m (typical 0.15-0.25; assumption)
  void validate() const;         // throws ParamError naming the field
};

// A table: its top as one box (legs left out, so the seated subject's knees fit under it),
// labelled label::kTable. Frame T on the floor under the centre of the top, x towards the seated
// subject's front (away from the chair), z up.
struct TableParams {
  Pose X_WT = Pose::Identity();
  double top_length_m = 1.20;     // along x, m (typical; assumption)
  double top_width_m = 0.80;      // along y, m (typical; assumption)
  double height_m = 0.74;         // top surface above the floor, m (office tables 0.72-0.76)
  double top_thickness_m = 0.03;  // m (assumption)
  void validate() const;
};

// A chair: seat and backrest as two boxes, labelled label::kChair. Frame C on the floor under the
// seat centre, x the way the sitter faces, z up; the backrest stands on the seat's rear (-x) edge.
struct ChairParams {
  Pose X_WC = Pose::Identity();
  double seat_width_m = 0.45;          // along y, m (typical; assumption)
  double seat_depth_m = 0.45;          // along x, m (typical; assumption)
  double seat_height_m = 0.45;         // seat surface above the floor, m (adult chairs 0.43-0.48)
  double seat_thickness_m = 0.05;      // m (assumption)
  double backrest_height_m = 0.40;     // above the seat surface, m; 0 = a stool (assumption)
  double backrest_thickness_m = 0.03;  // m (assumption)
  void validate() const;
};

struct PhysicsWorldParams {
  bool floor = true;  // the plane z = 0
  bool rollator = true;
  RollatorParams rollator_params;
  bool subject = true;  // body proxies (needs a BodyModel)
  std::optional<TreadmillParams> treadmill;
  std::optional<TableParams> table;
  std::optional<ChairParams> chair;
  // Body-rollator penetration shallower than this is not a contact, m (GJK/EPA round-off is far
  // below it; half a millimetre is well under any surface the sensors resolve).
  double contact_tolerance_m = 0.5e-3;
  // Foot-support clearance up to this counts as contact, m (FootContact::in_contact).
  double foot_contact_tolerance_m = 1e-3;
  // The hands hold the grips: hand-handle contact is expected, not an error of the scene.
  bool hands_hold_handles = true;
  void validate() const;  // throws ParamError naming the field
};

// A body segment's proxy in the segment frame: a chain of two or three balls; the solid is the
// union of the tapered capsules (convex hulls) of consecutive balls.
struct ProxyBall {
  Eigen::Vector3d p_S = Eigen::Vector3d::Zero();  // centre, m
  double r_m = 0.0;                               // radius, m
};
struct SegmentProxy {
  std::array<ProxyBall, 3> balls{};
  int count = 0;  // 2 or 3
};
std::array<SegmentProxy, kSegmentCount> make_segment_proxies(const BodyModel& body);

// The rollator's tubes, grips and wheels (RollatorModel::tubes, the cylinders that are rendered).
std::vector<RollatorTube> make_rollator_tubes(const RollatorParams& params);

struct Ray {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitX();  // need not be unit length
  double max_range_m = 1.0;
};

// Where a ray enters a solid. A solid that contains the ray origin is not hit (a ranger mounted on
// a tube does not see that tube from inside).
struct RayHit {
  double distance_m = 0.0;                         // from the origin along the unit direction, m
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();   // hit point
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  // outward unit surface normal at the hit
  uint8_t label = 0;                               // part label (sim/core/part_labels.h)
};

// A body proxy that penetrates the rollator.
struct BodyRollatorContact {
  Segment segment = Segment::kPelvis;
  int tube = -1;                                  // index into PhysicsWorld::rollator_tubes()
  double depth_m = 0.0;                           // penetration depth, > contact_tolerance_m
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // deepest point, on the rollator's surface
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();  // the same point in the rollator frame
};

// A body proxy against a static box (table, chair, treadmill deck, box target): the signed
// distance between them, < 0 when the proxy penetrates the box.
struct BodyStaticContact {
  Segment segment = Segment::kPelvis;
  uint8_t label = 0;                              // the box's part label
  double distance_m = 0.0;                        // signed: > 0 apart, < 0 penetrating
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // nearest (or deepest) point on the box
};

// One foot against the support surfaces (floor, treadmill belt). Clearances are signed: > 0 above
// the surface, < 0 below it (penetrating), exact for the plane and the box faces.
struct FootContact {
  double clearance_m = std::numeric_limits<double>::infinity();  // lowest point of the foot proxy
  double heel_clearance_m = std::numeric_limits<double>::infinity();  // heel ball
  double toe_clearance_m = std::numeric_limits<double>::infinity();   // toe ball
  Eigen::Vector3d heel_point_W = Eigen::Vector3d::Zero();  // heel ball point nearest the support
  Eigen::Vector3d toe_point_W = Eigen::Vector3d::Zero();   // toe ball point nearest the support
  uint8_t support_label = 0;  // label::kFloor or kTreadmill; kBackground when nothing supports
  bool heel_contact = false;  // heel_clearance_m <= foot_contact_tolerance_m
  bool toe_contact = false;
  bool in_contact = false;  // heel_contact || toe_contact
};

class PhysicsWorld {
 public:
  // `body` may be null when params.subject is false; it must outlive the world. Throws ParamError.
  PhysicsWorld(const PhysicsWorldParams& params, const BodyModel* body);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const PhysicsWorldParams& params() const;
  bool has_rollator() const;
  bool has_subject() const;
  const std::vector<RollatorTube>& rollator_tubes() const;
  // Valid when has_subject().
  const std::array<SegmentProxy, kSegmentCount>& segment_proxies() const;

  // Static scene targets, for the ray queries: a box (centre and axes at X_AB), a sphere (centre
  // at X_AS) or a triangle mesh (its own frame at X_AM, rays hit its triangles exactly). A is the
  // world, or with on_rollator the rollator frame (X_WR of update(), with or without a rollator
  // built): such a target moves with it. Throws ParamError for an empty shape.
  void add_box(const Pose& X_AB, const Eigen::Vector3d& size_m, uint8_t label,
               bool on_rollator = false);
  void add_sphere(const Pose& X_AS, double radius_m, uint8_t label, bool on_rollator = false);
  void add_mesh(const Pose& X_AM, const TriangleMesh& mesh, uint8_t label,
                bool on_rollator = false);

  // Poses the rollator (state.X_WR) and the body proxies (state.body.X_WS). Allocation-free.
  void update(const MotionState& state);

  // The nearest surface along the ray within max_range_m, if any.
  std::optional<RayHit> ray_cast(const Eigen::Vector3d& origin_W,
                                 const Eigen::Vector3d& direction_W, double max_range_m) const;
  std::optional<RayHit> ray_cast(const Ray& ray) const;
  // hits[i] for rays[i]; the spans must have the same size.
  void ray_cast(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits) const;

  // Every body proxy that penetrates the rollator, the deepest tube per segment, in segment order.
  // `out` is cleared and refilled (keeps its capacity: allocation-free after warm-up).
  void body_rollator_contacts(std::vector<BodyRollatorContact>& out) const;
  // The deepest of them, if any. Allocation-free.
  std::optional<BodyRollatorContact> deepest_body_rollator_contact() const;

  // The nearest static box with `label` to segment's proxy, if there is such a box.
  // Allocation-free.
  std::optional<BodyStaticContact> body_static_distance(Segment segment, uint8_t label) const;
  // The deepest penetration of any body proxy into a static box with `label` beyond
  // contact_tolerance_m, if any (a subject reaching into the table). Allocation-free.
  std::optional<BodyStaticContact> deepest_body_static_contact(uint8_t label) const;

  // The foot's clearance to the support surfaces at the current state.
  FootContact foot_contact(Side side) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The first sample at which the body enters the rollator, over t_i = Stamp::of_frame(i, rate_hz)
// for t_i < duration_s.
struct TimedBodyRollatorContact {
  int64_t sample = 0;
  double t_s = 0.0;
  BodyRollatorContact contact;
};
// Steps `world` through `motion` (the world is left at the last state checked).
std::optional<TimedBodyRollatorContact> find_first_body_rollator_contact(PhysicsWorld& world,
                                                                         const MotionModel& motion,
                                                                         double duration_s,
                                                                         double rate_hz);
// One line for the error that refuses the scene: "the subject walks into the rollator: shank_l
// enters wheel_rear_l by 12.3 mm at t = 1.230000000 s (x 0.012 y 0.290 z 0.150 m in the rollator
// frame)".
std::string describe(const TimedBodyRollatorContact& contact, const PhysicsWorld& world);

}  // namespace gaitbench::sim
