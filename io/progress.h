// A one-line progress bar on stderr for long work (SPEC 8): drawn only when stderr is a
// terminal, silent otherwise (CI logs, pipes, tests). Redraws at most ~10 times a second.
#pragma once

#include <chrono>
#include <string>

namespace mannequin {

class ProgressBar {
 public:
  // `total` units of work (e.g. time steps). Disabled when stderr is not a terminal, or when
  // `enabled` is false.
  ProgressBar(std::string label, long total, bool enabled = true);
  ~ProgressBar();  // finishes the line if still drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Update(long done);
  void Finish();  // draws 100% and ends the line
  bool active() const { return active_; }

 private:
  void Draw(long done);

  std::string label_;
  long total_ = 0;
  bool active_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace mannequin
