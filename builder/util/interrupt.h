#pragma once
// SIGINT / SIGTERM in the builder. The handler only uses async-signal-safe calls:
// - inside a CooperativeInterrupts scope (a long loop such as `isoquad build`'s) it records the
//   signal and writes a one-line note; the loop checks interruptRequested() between steps, stops,
//   removes its temporaries and says what it left. A second signal ends the process at once.
// - elsewhere it unlinks the temporaries of the AtomicFiles being written (util/atomic_file.h)
//   and ends the process the default way, so no temporary outlives an interrupted command.
// SIGKILL cannot be caught: then temporaries (never final names) can remain.
#include <stdexcept>
#include <string>

namespace isoquad {

// Thrown where work stops because an interrupt was requested.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};

// Installs the SIGINT / SIGTERM handler (idempotent).
void installInterruptHandler();

// While one lives, a signal only sets the flag (see above).
class CooperativeInterrupts {
 public:
  CooperativeInterrupts();
  ~CooperativeInterrupts();
  CooperativeInterrupts(const CooperativeInterrupts&) = delete;
  CooperativeInterrupts& operator=(const CooperativeInterrupts&) = delete;
};

// True once SIGINT or SIGTERM arrived inside a CooperativeInterrupts scope.
bool interruptRequested();
// The signal that arrived (0 if none).
int interruptSignal();
// "SIGINT" / "SIGTERM" / "signal N".
std::string signalName(int sig);

// Registers a temporary for removal by the handler; returns its slot (-1 if the table is full:
// then it is only removed by its owner).
int registerTemporary(const std::string& path);
// Forgets slot `slot` (no-op for -1).
void unregisterTemporary(int slot);

}  // namespace isoquad
