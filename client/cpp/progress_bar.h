// Progress bar for long work (sweeps, jobs). On a terminal: one line redrawn
// in place, "[#####.....]  50/125  40%  312 pts/s  ETA 0.3 s", at most ten times
// a second. Elsewhere (logs, CI, pipes): a plain line at each new tenth of
// the work (at most one a second) and one at the end, so logs stay short.
//
// Thread safety: not thread-safe; call from one thread at a time (the sweep
// runner serializes its callbacks).
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace swingplate::cli {

class ProgressBar {
 public:
  // `terminal`: draw in place (the caller checks isatty); `what` names the work.
  ProgressBar(std::ostream& out, bool terminal, std::string what);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Update(uint64_t done, uint64_t total);
  // Ends the line (terminal) or prints the final count (plain); idempotent.
  void Finish();

  // "1.2 s", "3 min 04 s", for the ETA.
  static std::string FormatDuration(double seconds);

 private:
  std::string Line(uint64_t done, uint64_t total, double elapsed) const;

  std::ostream& out_;
  bool terminal_;
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  uint64_t done_ = 0;
  uint64_t total_ = 0;
  int last_tenth_ = -1;
  bool drawn_ = false;
  bool final_drawn_ = false;  // the line on screen already shows done == total
  bool finished_ = false;
};

// True if the stream is a terminal (std::cerr -> stderr, std::cout -> stdout).
bool IsTerminal(const std::ostream& out);

}  // namespace swingplate::cli
