#include "cli/cad_options.h"

#include <cstdio>

namespace isoquad::cli {

void addCadOptions(Args& args, const std::string& unit_help) {
  const cad::CadOptions d;
  char deflection[32], angle[32], max_edge[32];
  std::snprintf(deflection, sizeof deflection, "%g", d.deflection);
  std::snprintf(angle, sizeof angle, "%g", d.angle_deg);
  std::snprintf(max_edge, sizeof max_edge, "%g", d.max_edge);
  args.option("deflection", "REL", "CAD input (.step .stp .iges .igs .brep): largest distance between the triangles and the\n"
              "B-Rep surface, as a fraction of the bounding-box diagonal", std::string(deflection));
  args.option("deflection-angle", "DEG", "CAD input: largest angle between neighbouring triangles' normals on a curved face",
              std::string(angle));
  args.option("max-edge", "REL", "CAD input: longest triangle edge, as a fraction of the bounding-box diagonal (0: no limit)",
              std::string(max_edge));
  if (!unit_help.empty()) args.option("unit", "UNIT", unit_help);
}

bool readCadOptions(const Args& args, cad::CadOptions& out, std::string& error, bool unit_is_label) {
  if (!args.getDouble("deflection", out.deflection, error) || !args.getDouble("deflection-angle", out.angle_deg, error) ||
      !args.getDouble("max-edge", out.max_edge, error))
    return false;
  if (!(out.max_edge >= 0) || !(out.max_edge < 1)) return error = "--max-edge must be in [0, 1)", false;
  if (!(out.deflection > 0) || !(out.deflection < 1)) return error = "--deflection must be in (0, 1)", false;
  if (!(out.angle_deg > 0) || !(out.angle_deg < 90)) return error = "--deflection-angle must be in (0, 90)", false;
  const std::string unit = args.get("unit");
  if (unit == "mm" || unit == "m" || unit == "in") out.unit = unit;
  else if (!unit.empty() && !unit_is_label) return error = "--unit must be mm, m or in", false;
  return true;
}

}  // namespace isoquad::cli
