#include "temporary_registry.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

#include "cfplan/core/atomic_file.h"

namespace cfplan {
namespace internal {
namespace {

constexpr int kSlots = 64;                // outputs of all live transactions together
constexpr std::size_t kPathBytes = 4096;  // PATH_MAX

enum SlotState : int { kFree = 0, kFilling = 1, kActive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};

Slot g_slots[kSlots];

}  // namespace

int RegisterTemporary(const char* path) noexcept {
  const std::size_t length = std::strlen(path);
  if (length >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[i].path, path, length + 1);
    g_slots[i].state.store(kActive);
    return i;
  }
  return -1;
}

void UnregisterTemporary(int slot) noexcept {
  if (slot >= 0 && slot < kSlots) g_slots[slot].state.store(kFree);
}

void UnlinkRegisteredTemporaries() noexcept {
  for (Slot& slot : g_slots) {
    if (slot.state.load() == kActive) ::unlink(slot.path);
  }
}

}  // namespace internal

namespace {

constexpr int kSignals[] = {SIGINT,  SIGTERM, SIGHUP, SIGQUIT, SIGPIPE,
                            SIGABRT, SIGSEGV, SIGBUS, SIGFPE,  SIGILL};
struct sigaction g_previous[NSIG];
std::atomic<bool> g_installed{false};

bool IsFault(int signal_number) {
  return signal_number == SIGSEGV || signal_number == SIGBUS || signal_number == SIGFPE ||
         signal_number == SIGILL;
}

void OnFatalSignal(int signal_number) {
  internal::UnlinkRegisteredTemporaries();
  // Give the signal its previous action. A fault re-occurs when the handler returns and is then
  // handled as before (with its context, e.g. by a sanitizer); other signals are raised again
  // and delivered when the handler returns (the signal is blocked while it runs).
  ::sigaction(signal_number, &g_previous[signal_number], nullptr);
  if (!IsFault(signal_number)) ::raise(signal_number);
}

}  // namespace

void RemoveOutputTemporaries() noexcept { internal::UnlinkRegisteredTemporaries(); }

void RemoveOutputTemporariesOnSignals() {
  if (g_installed.exchange(true)) return;
  for (int signal_number : kSignals) {
    struct sigaction previous;
    if (::sigaction(signal_number, nullptr, &previous) != 0) continue;
    if (previous.sa_handler == SIG_IGN && !(previous.sa_flags & SA_SIGINFO)) continue;
    g_previous[signal_number] = previous;
    struct sigaction action;
    std::memset(&action, 0, sizeof(action));
    action.sa_handler = OnFatalSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    ::sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace cfplan
