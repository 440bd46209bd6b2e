#include "util/progress.h"

#include <cstdio>
#include <unistd.h>

namespace isoquad {
namespace {
std::string jsonEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') { o += '\\'; o += c; }
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o;
}
}  // namespace

Progress::Progress(Mode mode) : mode_(mode), start_(std::chrono::steady_clock::now()) {}

Progress Progress::fromFlags(bool quiet, bool json) {
  if (json) return Progress(Mode::Json);
  if (quiet || !isatty(STDERR_FILENO)) return Progress(Mode::Quiet);
  return Progress(Mode::Terminal);
}

double Progress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::report(const std::string& stage, size_t item, size_t total,
                      const std::string& detail) {
  if (mode_ == Mode::Quiet) return;
  std::lock_guard<std::mutex> lock(*mutex_);
  double t = elapsedSeconds();
  if (mode_ == Mode::Json) {
    std::fprintf(stderr, "{\"progress\":\"%s\",\"item\":%zu,\"total\":%zu,\"elapsed_s\":%.3f,\"detail\":\"%s\"}\n",
                 jsonEscape(stage).c_str(), item, total, t, jsonEscape(detail).c_str());
    return;
  }
  if (total > 0)
    std::fprintf(stderr, "\r\033[K[%7.1fs] %s %zu/%zu %s", t, stage.c_str(), item, total, detail.c_str());
  else
    std::fprintf(stderr, "\r\033[K[%7.1fs] %s %s", t, stage.c_str(), detail.c_str());
  std::fflush(stderr);
  line_open_ = true;
}

void Progress::done(const std::string& stage, const std::string& detail) {
  if (mode_ == Mode::Quiet) return;
  std::lock_guard<std::mutex> lock(*mutex_);
  double t = elapsedSeconds();
  if (mode_ == Mode::Json) {
    std::fprintf(stderr, "{\"done\":\"%s\",\"elapsed_s\":%.3f,\"detail\":\"%s\"}\n",
                 jsonEscape(stage).c_str(), t, jsonEscape(detail).c_str());
    return;
  }
  std::fprintf(stderr, "\r\033[K[%7.1fs] %s done %s\n", t, stage.c_str(), detail.c_str());
  line_open_ = false;
}

}  // namespace isoquad
