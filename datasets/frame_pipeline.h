#pragma once
// Depth frames are finished off the rendering thread: the caller (the Simulator's thread, which
// holds the GL context) renders each frame's clean images into a free slot and submits it; a pool
// of workers applies the sensor model (Simulator::apply_depth_model), encodes and writes the
// frame's images, several frames at once; each frame's frames.csv row is then written in the order
// submitted, by whichever worker completes the oldest frame, so the bytes do not depend on timing
// or on the number of workers. While every slot is in flight the caller, rather than block,
// finishes queued frames itself, as a worker would. The workers touch only the depth sensors' files
// of the DatasetWriter (frame PNGs, frames.csv); ground truth and scalar readings stay on the
// caller's thread. With no workers everything runs inline. A resumed run also queues rows salvaged
// from the killed run (submit_salvaged), so frames.csv keeps frame order whichever frames were
// rendered again.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "datasets/dataset_writer.h"
#include "sim/scene/simulator.h"

namespace gaitbench::datasets {

// The workers `gaitbench generate --threads N` runs beside the rendering thread: N, none for 1.
// Measured on the reference scene (rollator_kinect_feet, 2 cores; CPU by perf sampling): with the
// main thread rendering only, the total CPU bounds the rate, and one or two workers cost the same;
// two take up an uneven load (two Kinects in a scene, a frame slower than the next). llvmpipe's
// own rasteriser threads are best left at Mesa's default, one per core: LP_NUM_THREADS 0 (render
// on the main thread) and 2 execute the same instructions per render (callgrind: 24.0M for 0,
// 3.6M main + 20.5M rasterisers for 2), and 0, 1, 2 cost the same CPU within the machine's noise
// (generate: 1.67, 1.68, 1.60 s user+sys), but 0 and 1 put all or most of the render on the main
// thread's critical path.
int pipeline_workers(int threads);

class FramePipeline {
 public:
  // `workers` threads (0: inline); `slots` frames in flight at most (0: a default for `workers`).
  FramePipeline(const sim::Simulator& simulator, DatasetWriter& writer, int workers, int slots = 0);
  ~FramePipeline();  // stops the workers; unwritten frames are dropped (an error is under way)
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // A free slot to render a frame into; while all are in flight, finishes queued frames itself or
  // waits. Rethrows a worker error.
  sim::CleanDepth& acquire();
  // Queues the slot last acquired, rendered by Simulator::render_clean_depth (its sensor and
  // frame are in it).
  void submit();
  // Queues a frames.csv row whose images are already on disk (resume); `row` must outlive the
  // pipeline's finish().
  void submit_salvaged(size_t sensor, const std::string* row);
  // Returns once every submitted frame is written, finishing queued ones itself meanwhile.
  // Rethrows a worker error.
  void finish();

 private:
  struct Slot {
    sim::CleanDepth clean;
    sim::DepthFrame frame;
  };
  struct Job {
    int slot = -1;                     // a rendered frame in slots_[slot], or
    const std::string* row = nullptr;  // a salvaged row
    size_t sensor = 0;
    bool done = false;  // images written: its row may go once every older row has
  };
  void run(size_t worker);
  // Takes the oldest queued job, finishes its images with the lock released, marks it done and
  // commits what can be. Called with the lock held.
  void finish_next_locked(std::unique_lock<std::mutex>& lock,
                          std::vector<sim::DepthModelState>& scratch);
  // The caller's thread finishes a queued job (with its own scratch) if there is one; false if
  // there is none to take.
  bool help_locked(std::unique_lock<std::mutex>& lock);
  void stop_workers();
  void rethrow_locked();
  void push(const Job& job);
  Job& job_at(size_t k) { return jobs_[(head_ + k) % jobs_.size()]; }  // k-th oldest
  // The sensor model and the images of a job (no lock held).
  void finish_images(const Job& job, std::vector<sim::DepthModelState>& scratch);
  // Writes the rows of the oldest jobs that are done, in order, and frees their slots.
  void commit_locked();
  void write_row(const Job& job);

  const sim::Simulator& simulator_;
  DatasetWriter& writer_;
  std::vector<Slot> slots_;
  std::vector<int> free_;
  // Submitted and not yet committed, oldest first: a ring of count_ jobs from jobs_[head_], which
  // grows (rarely: many salvaged rows at once) and never shrinks, so queuing allocates nothing.
  std::vector<Job> jobs_;
  size_t head_ = 0;
  size_t count_ = 0;
  uint64_t head_seq_ = 0;  // jobs committed so far: the oldest job's number in submission order
  size_t taken_ = 0;       // the oldest taken_ jobs are taken by workers (in order)
  int acquired_ = -1;
  bool stop_ = false;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  // Per worker and one for the caller (inline, or helping), per depth sensor: the model's scratch.
  std::vector<std::vector<sim::DepthModelState>> scratch_;
  std::vector<std::thread> workers_;
};

}  // namespace gaitbench::datasets
