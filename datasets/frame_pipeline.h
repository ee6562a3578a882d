#pragma once
// Depth frames are encoded and written on a worker thread while the caller renders the next
// ones, so generation uses both cores. The worker touches only the depth sensors' files of the
// DatasetWriter (frame PNGs, frames.csv); ground truth and scalar readings stay on the caller's
// thread, and frames are written in the order submitted, so the bytes do not depend on timing.
// With one thread everything runs inline. A resumed run also queues rows salvaged from the killed
// run (submit_salvaged), so frames.csv keeps frame order whichever frames were rendered again.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "datasets/dataset_writer.h"

namespace gaitbench::datasets {

class FramePipeline {
 public:
  FramePipeline(DatasetWriter& writer, int threads, int slots = 3);
  ~FramePipeline();  // stops the worker; unwritten frames are dropped (an error is under way)
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // A free frame buffer to render into (waits while all are queued). Rethrows a worker error.
  sim::DepthFrame& acquire();
  // Queues the buffer last acquired, for depth sensor `sensor`.
  void submit(size_t sensor);
  // Queues a frames.csv row whose images are already on disk (resume); `row` must outlive the
  // pipeline's finish().
  void submit_salvaged(size_t sensor, const std::string* row);
  // Waits until every submitted frame is written. Rethrows a worker error.
  void finish();

 private:
  struct Job {
    int slot = -1;                     // a rendered frame in slots_[slot], or
    const std::string* row = nullptr;  // a salvaged row
    size_t sensor = 0;
  };
  void run();
  void rethrow_locked();
  void write(const Job& job);

  DatasetWriter& writer_;
  std::vector<sim::DepthFrame> slots_;
  std::vector<int> free_;
  std::deque<Job> queue_;
  int acquired_ = -1;
  int busy_ = 0;  // frames being written by the worker
  bool stop_ = false;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread worker_;
};

}  // namespace gaitbench::datasets
