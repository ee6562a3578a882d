#include "datasets/frame_pipeline.h"

#include <algorithm>

namespace gaitbench::datasets {

int pipeline_workers(int threads) { return threads > 1 ? threads : 0; }

FramePipeline::FramePipeline(const sim::Simulator& simulator, DatasetWriter& writer, int workers,
                             int slots)
    : simulator_(simulator), writer_(writer) {
  workers = std::max(workers, 0);
  // In flight: one rendering, one per worker, and as many again finished early and waiting for an
  // older frame's row.
  if (slots <= 0) slots = workers > 0 ? 2 * workers + 2 : 1;
  slots_.resize(static_cast<size_t>(slots));
  // Rendered frames hold a slot each, so only salvaged rows (resume) make the ring grow.
  jobs_.resize(static_cast<size_t>(slots + 2));
  for (int i = slots - 1; i >= 0; --i) free_.push_back(i);
  scratch_.resize(static_cast<size_t>(workers + 1));  // the last: the caller's (inline, helping)
  for (auto& per_sensor : scratch_) per_sensor.resize(simulator_.depth_sensors().size());
  try {
    for (int w = 0; w < workers; ++w) {
      workers_.emplace_back([this, w] { run(static_cast<size_t>(w)); });
    }
  } catch (...) {
    stop_workers();  // no thread may outlive a pipeline that failed to start
    throw;
  }
}

FramePipeline::~FramePipeline() { stop_workers(); }

void FramePipeline::stop_workers() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void FramePipeline::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

sim::CleanDepth& FramePipeline::acquire() {
  std::unique_lock lock(mutex_);
  // Rather than wait for a slot, the caller finishes a queued frame itself: the scheduler tends to
  // keep the workers on one core and the renderer on the other, and leaves the renderer's core
  // idle for a millisecond or more when it blocks (measured: 0.1 core-seconds of a 1.2 s run).
  while (free_.empty() && !error_) {
    if (!help_locked(lock)) changed_.wait(lock);
  }
  rethrow_locked();
  acquired_ = free_.back();
  free_.pop_back();
  return slots_[static_cast<size_t>(acquired_)].clean;
}

void FramePipeline::finish_images(const Job& job, std::vector<sim::DepthModelState>& scratch) {
  if (job.slot < 0) return;
  Slot& slot = slots_[static_cast<size_t>(job.slot)];
  simulator_.apply_depth_model(slot.clean, scratch.at(job.sensor), slot.frame);
  writer_.write_depth_images(job.sensor, slot.frame);
}

void FramePipeline::write_row(const Job& job) {
  if (job.row != nullptr) {
    writer_.write_salvaged_frame(job.sensor, *job.row);
  } else {
    writer_.write_depth_row(job.sensor, slots_[static_cast<size_t>(job.slot)].frame);
  }
}

void FramePipeline::push(const Job& job) {
  if (workers_.empty()) {
    // Inline, on the caller's thread; the slot is free again whether or not this throws.
    if (job.slot >= 0) free_.push_back(job.slot);
    finish_images(job, scratch_.back());
    write_row(job);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    rethrow_locked();
    if (count_ == jobs_.size()) {
      std::vector<Job> bigger(2 * jobs_.size());
      for (size_t k = 0; k < count_; ++k) bigger[k] = job_at(k);
      jobs_.swap(bigger);
      head_ = 0;
    }
    job_at(count_++) = job;
  }
  changed_.notify_all();
}

void FramePipeline::submit() {
  const int slot = acquired_;
  acquired_ = -1;
  push(Job{slot, nullptr, slots_[static_cast<size_t>(slot)].clean.sensor});
}

void FramePipeline::submit_salvaged(size_t sensor, const std::string* row) {
  push(Job{-1, row, sensor});
}

void FramePipeline::finish() {
  std::unique_lock lock(mutex_);
  while (count_ > 0 && !error_) {
    if (!help_locked(lock)) changed_.wait(lock);  // the drain on every core, as in acquire()
  }
  rethrow_locked();
}

void FramePipeline::commit_locked() {
  // Rows go out under the lock, so one thread at a time writes frames.csv, oldest frame first.
  while (!error_ && count_ > 0 && job_at(0).done) {
    const Job job = job_at(0);
    try {
      write_row(job);
    } catch (...) {
      error_ = std::current_exception();
      return;
    }
    if (job.slot >= 0) free_.push_back(job.slot);
    head_ = (head_ + 1) % jobs_.size();
    --count_;
    ++head_seq_;
    --taken_;
  }
}

bool FramePipeline::help_locked(std::unique_lock<std::mutex>& lock) {
  if (workers_.empty() || stop_ || error_ || taken_ == count_) return false;
  finish_next_locked(lock, scratch_.back());
  return true;
}

void FramePipeline::finish_next_locked(std::unique_lock<std::mutex>& lock,
                                       std::vector<sim::DepthModelState>& scratch) {
  // Found again by its number: the ring may grow meanwhile, and the job leaves it only once done.
  const uint64_t seq = head_seq_ + taken_;
  const Job copy = job_at(taken_++);
  lock.unlock();
  std::exception_ptr error;
  try {
    finish_images(copy, scratch);
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  if (error) {
    if (!error_) error_ = error;
  } else {
    job_at(static_cast<size_t>(seq - head_seq_)).done = true;
    commit_locked();
  }
  changed_.notify_all();
}

void FramePipeline::run(size_t worker) {
  std::vector<sim::DepthModelState>& scratch = scratch_[worker];
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stop_ || (!error_ && taken_ < count_); });
    if (stop_) return;
    finish_next_locked(lock, scratch);
  }
}

}  // namespace gaitbench::datasets
