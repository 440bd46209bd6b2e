#pragma once
// A number as error messages of builder/param/global print it (6 significant digits).
#include <cstdio>
#include <string>

namespace isoquad::param {

inline std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

}  // namespace isoquad::param
