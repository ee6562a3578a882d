// Micro-benchmark of the walking gait: one evaluate(t) (full body pose, rollator pose, arms on
// the handles) at 100 Hz sample times of a rollator walk at 0.8 m/s, and the planning of a 60 s
// walk (steps, pelvis path, heel-rise tables), as the Simulator does once per run.

#include <benchmark/benchmark.h>

#include "sim/body/anthropometry.h"
#include "sim/motion/gait_shape.h"
#include "sim/motion/walking_gait.h"

namespace gaitbench::sim {
namespace {

WalkingGaitParams rollator_walk(const BodyModel& body, double duration_s) {
  WalkingGaitParams wp;
  wp.shape = normal_gait(0.8, body.params.height_m, 0.0, 0.12, true);
  wp.duration_s = duration_s;
  wp.holds_rollator = true;
  return wp;
}

void BM_WalkingGaitEvaluate(benchmark::State& bm) {
  const BodyModel body = make_body_model({Sex::kMale, 1.75, 75.0});
  const WalkingGait walk(body, rollator_walk(body, 60.0));
  MotionState state;
  int64_t i = 0;
  for (auto _ : bm) {
    walk.evaluate(static_cast<double>(i % 6000) * 0.01, state);
    ++i;
    benchmark::DoNotOptimize(state.body.p_WCom);
  }
  bm.SetItemsProcessed(bm.iterations());
}
BENCHMARK(BM_WalkingGaitEvaluate);

void BM_WalkingGaitPlan60s(benchmark::State& bm) {
  const BodyModel body = make_body_model({Sex::kMale, 1.75, 75.0});
  const WalkingGaitParams wp = rollator_walk(body, 60.0);
  for (auto _ : bm) {
    const WalkingGait walk(body, wp);
    benchmark::DoNotOptimize(walk.planned_steps().data());
  }
}
BENCHMARK(BM_WalkingGaitPlan60s)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gaitbench::sim
