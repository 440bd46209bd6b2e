#pragma once
// The CAD input options every command that reads meshes shares (--deflection,
// --deflection-angle, --unit): how STEP/IGES/BREP files are triangulated and in which unit.
#include <string>

#include "cli/args.h"
#include "mesh/cad/read_cad.h"

namespace isoquad::cli {

// Declares the options on `args`; `unit_help` is the --unit help text ("" to leave --unit out).
void addCadOptions(Args& args, const std::string& unit_help);
// Returns false and fills `error` when a value is out of range or --unit is not mm, m or in
// (with `unit_is_label`, any --unit is accepted and only mm, m and in convert CAD input).
bool readCadOptions(const Args& args, cad::CadOptions& out, std::string& error, bool unit_is_label = false);

}  // namespace isoquad::cli
