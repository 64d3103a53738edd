#include "progress_bar.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace swingplate::cli {

bool IsTerminal(const std::ostream& out) {
  if (&out == &std::cerr || &out == &std::clog) return isatty(fileno(stderr)) != 0;
  if (&out == &std::cout) return isatty(fileno(stdout)) != 0;
  return false;
}

ProgressBar::ProgressBar(std::ostream& out, bool terminal, std::string what)
    : out_(out),
      terminal_(terminal),
      what_(std::move(what)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { Finish(); }

std::string ProgressBar::FormatDuration(double seconds) {
  char text[32];
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 60) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < 3600) {
    std::snprintf(text, sizeof text, "%d min %02d s", static_cast<int>(seconds) / 60,
                  static_cast<int>(seconds) % 60);
  } else {
    std::snprintf(text, sizeof text, "%d h %02d min", static_cast<int>(seconds) / 3600,
                  static_cast<int>(seconds) % 3600 / 60);
  }
  return text;
}

std::string ProgressBar::Line(uint64_t done, uint64_t total, double elapsed) const {
  const double fraction = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0.0;
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : NAN;
  std::ostringstream line;
  line << what_ << " ";
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    line << "[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] ";
  }
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "%llu/%llu %3.0f%%  %.4g/s  ",
                static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                100.0 * fraction, rate);
  line << numbers;
  if (done < total) {
    line << "ETA " << FormatDuration(eta);
  } else {
    line << "done in " << FormatDuration(elapsed);
  }
  return line.str();
}

void ProgressBar::Update(uint64_t done, uint64_t total) {
  done_ = done;
  total_ = total;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (terminal_) {
    if (done < total && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    drawn_ = true;
    final_drawn_ = done >= total;
    out_ << "\r\033[K" << Line(done, total, elapsed) << std::flush;
    return;
  }
  // Plain lines: at a new tenth of the work, at most one a second, and the end.
  const int tenth = total > 0 ? static_cast<int>(10 * done / total) : 10;
  const bool end = done >= total;
  if (!end && (tenth == last_tenth_ || now - last_draw_ < std::chrono::seconds(1))) return;
  if (end && last_tenth_ == 10) return;
  last_tenth_ = end ? 10 : tenth;
  last_draw_ = now;
  drawn_ = true;
  out_ << Line(done, total, elapsed) << "\n" << std::flush;
}

void ProgressBar::Finish() {
  if (finished_) return;
  finished_ = true;
  if (!drawn_) return;
  if (terminal_) {
    // The final line is drawn once: redrawing it printed it twice wherever
    // \r does not return (logs, `script`, CI consoles).
    if (!final_drawn_) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      out_ << "\r\033[K" << Line(done_, total_, elapsed);
    }
    out_ << "\n" << std::flush;
  }
}

}  // namespace swingplate::cli
