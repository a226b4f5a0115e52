#pragma once
// A tiny progress bar on stderr for long work; drawn only when stderr is a terminal and the
// command is not --quiet, so that logs, pipes and tests stay clean.

#include <chrono>
#include <string>

namespace cfplan::app {

/// Shows `label [=====>    ] done/total` on stderr, redrawn at most every 100 ms.
class ProgressBar {
 public:
  /// @param label what is being done; @param total number of steps, >= 0.
  /// @param quiet never draw (the command's --quiet).
  ProgressBar(std::string label, int total, bool quiet);
  /// Clears the bar.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Marks `steps` more steps done and redraws when due.
  void Advance(int steps = 1);
  /// Sets the steps done and the total (for work whose size grows as it goes, e.g. a graph), and
  /// redraws when due.
  void Update(int done, int total);
  /// True when the bar is drawn (stderr is a terminal and not quiet).
  bool enabled() const { return enabled_; }

 private:
  void Draw();

  std::string label_;
  int total_;
  int done_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace cfplan::app
