#include "util/parameter_header.h"

#include <stdexcept>

namespace isoquad {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

ParameterHeader parseParameterHeader(const std::string& cell) {
  const std::string text = trim(cell);
  ParameterHeader h;
  const size_t open = text.find('[');
  if (open == std::string::npos) {
    if (text.find(']') != std::string::npos)
      throw std::invalid_argument("'" + text + "': a ']' without '[' (a unit is written name[unit])");
    h.name = text;
  } else {
    if (text.back() != ']')
      throw std::invalid_argument("'" + text + "': the unit must close the cell, as in name[unit]");
    h.name = trim(text.substr(0, open));
    h.unit = trim(text.substr(open + 1, text.size() - open - 2));
    if (h.unit.find_first_of("[]") != std::string::npos)
      throw std::invalid_argument("'" + text + "': brackets inside the [unit]");
    if (h.unit.empty()) throw std::invalid_argument("'" + text + "': empty unit '[]' (leave the brackets out)");
  }
  if (h.name.empty()) throw std::invalid_argument("'" + text + "': empty parameter name");
  return h;
}

void checkParameterUnit(const std::string& unit) {
  if (unit.find_first_of("[]") != std::string::npos)
    throw std::invalid_argument("unit '" + unit + "' holds a bracket (it is written name[unit] in tables)");
}

std::string parameterHeader(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + "[" + unit + "]";
}

}  // namespace isoquad
