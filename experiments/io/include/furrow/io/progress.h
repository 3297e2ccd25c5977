#pragma once
// Internal: progress of a long step on stderr (suite.cc's episodes and renders, the
// demonstrations recorded before a run or by `furrow demos`).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace furrow::ui {

inline std::string format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60) std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof(buf), "%lds", t);
  return buf;
}

/// Progress on stderr: a bar redrawn in place on a terminal, plain lines (every 5 % or 10 s)
/// otherwise. Not thread-safe: call under a lock.
class Progress {
 public:
  /// `what` is counted in `unit`s ("episodes", "demonstrations").
  Progress(std::string what, size_t total, bool tty, std::string unit = "episodes")
      : name_(std::move(what)), unit_(std::move(unit)), total_(total), tty_(tty) {}

  void episode_done(bool success = true) {
    ++done_;
    failures_ += !success;
    const double t = seconds();
    const bool last = done_ == total_;
    if (tty_) {
      if (last || t - drawn_ >= 0.2) draw(t, "\r");
      if (last) std::fputc('\n', stderr);
    } else if (last || done_ * 20 / std::max<size_t>(total_, 1) != (done_ - 1) * 20 / std::max<size_t>(total_, 1) ||
               t - drawn_ >= 10.0) {
      draw(t, "");
      std::fputc('\n', stderr);
    }
  }

  /// A line of its own between the progress lines ("furrow: <text>").
  void note(const std::string& text) {
    std::fprintf(stderr, "%sfurrow: %s\n", tty_ ? "\r\033[K" : "", text.c_str());
    drawn_ = -1e9;  // redraw the bar at the next episode
  }

  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  void draw(double t, const char* prefix) {
    drawn_ = t;
    const double rate = t > 0.0 ? done_ / t : 0.0;
    const double eta = rate > 0.0 ? (total_ - done_) / rate : NAN;
    constexpr int kWidth = 28;
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::string bar = tty_ ? "[" + std::string(size_t(filled), '#') + std::string(size_t(kWidth - filled), '.') + "] " : "";
    std::fprintf(stderr, "%sfurrow %s: %s%zu/%zu %s, %.1f/s, ETA %s", prefix, name_.c_str(), bar.c_str(), done_,
                 total_, unit_.c_str(), rate, format_duration(eta).c_str());
    if (unit_ == "episodes") std::fprintf(stderr, ", %zu failed", failures_);
    if (tty_) std::fputs("\033[K", stderr);  // clear the rest of the line
    std::fflush(stderr);
  }

  std::string name_, unit_;
  size_t total_ = 0, done_ = 0, failures_ = 0;
  bool tty_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double drawn_ = -1e9;
};


/// Show progress for a preparation of at least this many demonstrations (about 5 s of one core).
inline constexpr size_t kShowDemoProgress = 500;

}  // namespace furrow::ui
