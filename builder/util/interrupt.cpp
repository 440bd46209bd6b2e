// The signal handler and the table of temporaries it may unlink. Everything the handler touches
// is a lock-free atomic or a fixed char array, and it calls only write, unlink, signal and raise
// (all async-signal-safe in POSIX).
#include "util/interrupt.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace isoquad {
namespace {

constexpr int kSlots = 256;
constexpr size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<bool> g_used[kSlots];
std::atomic<int> g_cooperative{0};
std::atomic<int> g_signal{0};
std::atomic<bool> g_noted{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

void say(const char* s) { (void)!::write(2, s, std::strlen(s)); }

extern "C" void onSignal(int sig) {
  if (g_cooperative.load() > 0 && !g_noted.exchange(true)) {
    g_signal.store(sig);
    say(sig == SIGINT ? "\nisoquad: SIGINT received: stopping after the current step (again to stop at once)\n"
                      : "\nisoquad: SIGTERM received: stopping after the current step (again to stop at once)\n");
    return;
  }
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i].load()) ::unlink(g_paths[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void installInterruptHandler() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa = {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // a slow read or write carries on; loops poll the flag
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
  });
}

CooperativeInterrupts::CooperativeInterrupts() { ++g_cooperative; }
CooperativeInterrupts::~CooperativeInterrupts() { --g_cooperative; }

bool interruptRequested() { return g_signal.load() != 0; }
int interruptSignal() { return g_signal.load(); }

std::string signalName(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(sig);
}

int registerTemporary(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  static std::mutex claim;  // owners claim slots one at a time; the handler only reads
  std::lock_guard<std::mutex> lock(claim);
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i].load()) continue;
    std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
    g_used[i].store(true);  // after the copy: the handler never sees a half-written path
    return i;
  }
  return -1;
}

void unregisterTemporary(int slot) {
  if (slot >= 0 && slot < kSlots) g_used[slot].store(false);
}

}  // namespace isoquad
