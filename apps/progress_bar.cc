#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace cfplan::app {
namespace {
constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);
}  // namespace

ProgressBar::ProgressBar(std::string label, int total, bool quiet)
    : label_(std::move(label)), total_(std::max(total, 0)), enabled_(!quiet && ::isatty(2) == 1) {
  if (enabled_) Draw();
}

ProgressBar::~ProgressBar() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

void ProgressBar::Advance(int steps) {
  done_ = std::min(done_ + steps, total_);
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done_ == total_ || now - last_draw_ >= kRedrawInterval) Draw();
}

void ProgressBar::Update(int done, int total) {
  total_ = std::max(total, 0);
  done_ = std::clamp(done, 0, total_);
  Advance(0);
}

void ProgressBar::Draw() {
  last_draw_ = std::chrono::steady_clock::now();
  const int filled = total_ > 0 ? done_ * kBarWidth / total_ : kBarWidth;
  std::string bar(static_cast<std::size_t>(filled), '=');
  if (filled < kBarWidth) bar += '>';
  bar.resize(kBarWidth, ' ');
  std::fprintf(stderr, "\r%s [%s] %d/%d", label_.c_str(), bar.c_str(), done_, total_);
  std::fflush(stderr);
}

}  // namespace cfplan::app
