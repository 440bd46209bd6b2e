#pragma once
// Progress of long stages. Library code reports through a Progress&; the CLI chooses how it
// shows: a live line on a terminal (instance i/N, stage, elapsed), JSON lines on stderr for
// scripts (--json), or nothing (--quiet). Thread-safe: instances are meshed in parallel.
#include <chrono>
#include <memory>
#include <mutex>
#include <string>

namespace isoquad {

class Progress {
 public:
  enum class Mode { Terminal, Json, Quiet };
  explicit Progress(Mode mode = Mode::Quiet);
  // Terminal if stderr is a TTY, else Quiet; Json / Quiet when asked for.
  static Progress fromFlags(bool quiet, bool json);

  // `item` counts from 1; total 0 means a stage with no count.
  void report(const std::string& stage, size_t item = 0, size_t total = 0,
              const std::string& detail = "");
  // A stage finished: ends the live line on a terminal.
  void done(const std::string& stage, const std::string& detail = "");
  double elapsedSeconds() const;
  Mode mode() const { return mode_; }

 private:
  Mode mode_;
  std::chrono::steady_clock::time_point start_;
  std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
  bool line_open_ = false;
};

}  // namespace isoquad
