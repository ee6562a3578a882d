#include "datasets/frame_pipeline.h"

namespace gaitbench::datasets {

FramePipeline::FramePipeline(DatasetWriter& writer, int threads, int slots)
    : writer_(writer), slots_(static_cast<size_t>(threads > 1 ? slots : 1)) {
  for (int i = 0; i < static_cast<int>(slots_.size()); ++i) free_.push_back(i);
  if (threads > 1) worker_ = std::thread([this] { run(); });
}

FramePipeline::~FramePipeline() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FramePipeline::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

sim::DepthFrame& FramePipeline::acquire() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !free_.empty() || error_; });
  rethrow_locked();
  acquired_ = free_.back();
  free_.pop_back();
  return slots_[static_cast<size_t>(acquired_)];
}

void FramePipeline::write(const Job& job) {
  if (job.row != nullptr) {
    writer_.write_salvaged_frame(job.sensor, *job.row);
  } else {
    writer_.write_depth_frame(job.sensor, slots_[static_cast<size_t>(job.slot)]);
  }
}

void FramePipeline::submit(size_t sensor) {
  const Job job{acquired_, nullptr, sensor};
  acquired_ = -1;
  if (!worker_.joinable()) {
    // One thread: write now, on the caller's thread.
    free_.push_back(job.slot);
    write(job);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    rethrow_locked();
    queue_.push_back(job);
  }
  changed_.notify_all();
}

void FramePipeline::submit_salvaged(size_t sensor, const std::string* row) {
  const Job job{-1, row, sensor};
  if (!worker_.joinable()) {
    write(job);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    rethrow_locked();
    queue_.push_back(job);
  }
  changed_.notify_all();
}

void FramePipeline::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && busy_ == 0) || error_; });
  rethrow_locked();
}

void FramePipeline::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    const Job job = queue_.front();
    queue_.pop_front();
    ++busy_;
    lock.unlock();
    std::exception_ptr error;
    try {
      write(job);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    --busy_;
    if (job.slot >= 0) free_.push_back(job.slot);
    if (error) {
      error_ = error;
      queue_.clear();
    }
    changed_.notify_all();
  }
}

}  // namespace gaitbench::datasets
