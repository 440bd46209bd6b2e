#include "rom/provenance.h"

#include <ctime>

#include "rom/sha256.h"

#ifndef ISOQUAD_VERSION_STRING
#define ISOQUAD_VERSION_STRING "unknown"
#endif

namespace isoquad::rom {

std::string utcNow() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Provenance makeProvenance(const std::string& command_line, const std::string& family,
                          const std::vector<std::string>& inputs) {
  Provenance p;
  p.builder_version = std::string("isoquad ") + ISOQUAD_VERSION_STRING;
  p.created_utc = utcNow();
  p.command_line = command_line;
  p.family = family;
  for (const auto& path : inputs) p.inputs.push_back({path, sha256File(path)});
  return p;
}

}  // namespace isoquad::rom
