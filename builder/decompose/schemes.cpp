// The one name table of each layout-scheme enum (schemes.h).
#include "decompose/schemes.h"

namespace isoquad {

namespace {
template <class E, size_t N>
const char* nameIn(const char* const (&names)[N], E e) {
  static_assert(N == size_t(E::Count), "one name per value");
  return size_t(e) < N ? names[size_t(e)] : "?";
}
}  // namespace

const char* schemeName(PantScheme s) {
  static const char* const names[] = {"hub-ring", "four-cuboid", "corner-grid"};
  return nameIn(names, s);
}
const char* schemeName(LoopsScheme s) {
  static const char* const names[] = {"sectors", "pants"};
  return nameIn(names, s);
}
const char* schemeName(HubRule s) {
  static const char* const names[] = {"config", "sharp", "shortest", "longest"};
  return nameIn(names, s);
}
const char* schemeName(HubSquare s) {
  static const char* const names[] = {"auto", "curvature", "level"};
  return nameIn(names, s);
}
const char* schemeName(CuboidConstruction s) {
  static const char* const names[] = {"harmonic-lines", "paper-maps"};
  return nameIn(names, s);
}

}  // namespace isoquad
