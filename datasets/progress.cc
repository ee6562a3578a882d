#include "datasets/progress.h"

#include <cstdio>

namespace gaitbench::datasets {

Progress::Progress(bool enabled, std::string label, int64_t total)
    : enabled_(enabled),
      label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (enabled_ && last_s_ >= 0 && last_done_ >= 0) std::fprintf(stderr, "\n");
}

void Progress::update(int64_t done, int64_t reused) {
  if (!enabled_) return;
  last_done_ = done;
  last_reused_ = reused;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (last_s_ >= 0 && elapsed - last_s_ < 0.25) return;
  last_s_ = elapsed;
  print(done, reused, elapsed);
}

void Progress::finish() {
  if (!enabled_ || last_done_ < 0) return;
  print(last_done_, last_reused_,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  std::fprintf(stderr, "\n");
  std::fflush(stderr);
  last_done_ = -1;
}

void Progress::print(int64_t done, int64_t reused, double elapsed_s) {
  const int64_t rendered = done - reused;
  const double rate = elapsed_s > 0 ? static_cast<double>(rendered) / elapsed_s : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  char reused_text[48] = "";
  if (reused > 0) {
    std::snprintf(reused_text, sizeof(reused_text), " (%lld reused)",
                  static_cast<long long>(reused));
  }
  std::fprintf(stderr, "\r%s%s%lld/%lld frames%s  %.1f frames/s  ETA %.0f s   ", label_.c_str(),
               label_.empty() ? "" : "  ", static_cast<long long>(done),
               static_cast<long long>(total_), reused_text, rate, eta);
  std::fflush(stderr);
}

}  // namespace gaitbench::datasets
