#pragma once
// What the Simulator builds from a scene's subject and motion keys beyond walking: the
// anthropometry (table and per-subject variation), the running and seated-reaching motion models,
// the still seated calibration posture, and the table and chair of seated scenes. Walking,
// treadmill walking and standing still stay with WalkingGait (simulator.cc).

#include <memory>
#include <optional>

#include "sim/body/anthropometry.h"
#include "sim/motion/motion_model.h"
#include "sim/scene/scene.h"
#include "sim/world/physics_world.h"

namespace gaitbench::sim {

// subject.* as anthropometry parameters (the variation drawn from the scene seed).
AnthropometryParams anthropometry_params(const Scene& scene);

// Seated at the table: seated_reach, or static in the seated_calibration posture.
bool is_seated(const MotionSpec& motion);
// On a treadmill belt: treadmill_walk or treadmill_run.
bool on_treadmill(const MotionSpec& motion);

// The table and chair of a seated scene (table.*, chair.*), as Bullet and the renderer take them.
struct Furniture {
  TableParams table;
  ChairParams chair;
};
std::optional<Furniture> furniture(const Scene& scene);

// The motion model for treadmill_run, seated_reach and static seated_calibration; nullptr for the
// types WalkingGait serves. Throws InputError naming the motion key for parameters it refuses.
std::unique_ptr<MotionModel> make_motion_model(const Scene& scene, const BodyModel& body);

// Steps the world through the motion at gt_rate_hz and throws InputError naming table.xyz_m when
// the subject enters the table (a seated scene whose targets or table the body cannot clear).
void check_subject_clears_table(PhysicsWorld& world, const MotionModel& motion, const Scene& scene);

}  // namespace gaitbench::sim
