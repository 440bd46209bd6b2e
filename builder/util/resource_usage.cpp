#include "util/resource_usage.h"

#include <sys/resource.h>

namespace isoquad {

size_t peakResidentBytes() {
  rusage ru{};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
  return size_t(ru.ru_maxrss) * 1024;  // Linux reports kilobytes
}

}  // namespace isoquad
