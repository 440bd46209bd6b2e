#pragma once
// A parameter column's header cell in a family table or design: `name` or `name[unit]`
// (`height[mm]`, `angle [deg]`). The unit is a label carried into the ROM (Parameter.unit) and
// shown wherever the parameter is; values are never converted.
#include <string>

namespace isoquad {

struct ParameterHeader {
  std::string name;
  std::string unit;  // "" when the cell has no [unit]
};

// Returns `cell` split into name and unit (both trimmed); throws std::invalid_argument saying
// what is wrong: an empty name, an empty `[]`, or a bracket anywhere but around a trailing unit.
ParameterHeader parseParameterHeader(const std::string& cell);

// Throws std::invalid_argument when `unit` cannot stand between the brackets of a header cell
// (it holds a '[' or ']').
void checkParameterUnit(const std::string& unit);

// Returns the cell parseParameterHeader reads back as (name, unit): `name[unit]`, or `name`.
std::string parameterHeader(const std::string& name, const std::string& unit);

}  // namespace isoquad
