#pragma once
// CAD fixtures for cad_test.cpp, built with OpenCASCADE and written under ISOQUAD_TEST_OUT;
// each returns the file's path (lengths in mm; `unit` is the unit the STEP file is written in).
#include <string>

namespace cad_fixtures {

std::string boxStep(const std::string& name, const char* unit = "MM");  // 10 x 20 x 30 box
std::string filletedBoxStep(const std::string& name);  // the box, vertical edges rounded r = 3
// The same of size x by y by z, as STEP and as IGES (B-Rep mode).
std::string filletedBoxStep(const std::string& name, double x, double y, double z);
std::string filletedBoxIges(const std::string& name, double x, double y, double z);
// An x by y by z box whose side y = y is an arc (a vertical cylinder of radius y round the
// middle of the side y = 0), as STEP and IGES: six four-cornered faces, one curved.
std::string archedBoxStep(const std::string& name, double x, double y, double z);
std::string archedBoxIges(const std::string& name, double x, double y, double z);
std::string cylinderStep(const std::string& name);     // r = 5, h = 10
// Cylinders r = 10 along x (x in [-30, 30]) and r = 5 along z (z in [0, 25]) fused: a tee.
std::string teeStep(const std::string& name);
std::string boxBrep(const std::string& name);          // the box as BREP (no unit)
std::string assemblyStep(const std::string& name);     // the box and a cylinder: two solids
std::string openSolidBrep(const std::string& name);    // a solid of the box's first 5 faces
std::string openShellBrep(const std::string& name);    // those 5 faces as a shell
std::string vertexBrep(const std::string& name);       // a lone vertex: no faces

}  // namespace cad_fixtures
