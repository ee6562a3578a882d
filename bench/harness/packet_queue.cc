#include "bench/harness/packet_queue.h"

namespace gaitbench::bench {

PacketQueue::PacketQueue(int capacity)
    : packets_(static_cast<size_t>(capacity < 1 ? 1 : capacity)) {
  for (size_t i = 0; i < packets_.size(); ++i) free_.push_back(static_cast<int>(i));
}

int PacketQueue::acquire() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return cancelled_ || !free_.empty(); });
  if (cancelled_) return -1;
  const int slot = free_.front();
  free_.pop_front();
  return slot;
}

void PacketQueue::push(int slot) {
  {
    std::lock_guard lock(mutex_);
    full_.push_back(slot);
  }
  changed_.notify_all();
}

void PacketQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

int PacketQueue::pop() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return closed_ || !full_.empty(); });
  if (full_.empty()) return -1;
  const int slot = full_.front();
  full_.pop_front();
  return slot;
}

void PacketQueue::release(int slot) {
  {
    std::lock_guard lock(mutex_);
    free_.push_back(slot);
  }
  changed_.notify_all();
}

void PacketQueue::cancel() {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
  }
  changed_.notify_all();
}

}  // namespace gaitbench::bench
