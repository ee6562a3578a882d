#pragma once
// The bounded queue between the simulation thread and the tracker thread of `gaitbench run`: a
// fixed ring of FrameSet packets (allocated once, reused), handed back and forth by index, so the
// simulation runs at most `capacity` frames ahead and nothing is allocated per frame.

#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

#include "algorithms/frame_set.h"
#include "bench/metrics/sequence.h"
#include "sim/core/image.h"

namespace gaitbench::bench {

// One FrameSet with the images its views point into and the truth reference trackers get.
struct FramePacket {
  algorithms::FrameSet frames;
  std::vector<sim::DepthImageMm> images;  // sized once: the views' pointers stay valid
  algorithms::ReferenceTruth truth;
  // --inject-outliers: the scored frame was corrupted in `images`; `clean` holds it as rendered
  // (for the trackers' clean twins).
  bool injected = false;
  sim::DepthImageMm clean;
};

class PacketQueue {
 public:
  explicit PacketQueue(int capacity);
  FramePacket& packet(int slot) { return packets_[static_cast<size_t>(slot)]; }

  // Producer: a free slot to fill (blocks), or -1 once the consumer has cancelled.
  int acquire();
  void push(int slot);
  // No more packets (also after a producer failure).
  void close();

  // Consumer: the next filled slot in order (blocks), or -1 when closed and drained.
  int pop();
  void release(int slot);
  // The consumer gives up: acquire() returns -1 from now on.
  void cancel();

 private:
  std::vector<FramePacket> packets_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<int> free_;
  std::deque<int> full_;
  bool closed_ = false;
  bool cancelled_ = false;
};

}  // namespace gaitbench::bench
