// libFuzzer target over the CAD reader (builder/mesh/cad): any bytes as a STEP file must give a
// triangulated B-Rep or a MeshError, never a crash. The reader is compiled here with
// instrumentation; OpenCASCADE itself is Debian's (not instrumented).
#include <cstddef>
#include <cstdint>
#include <string>

#include "mesh/cad/read_cad.h"
#include "mesh/mesh_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  isoquad::cad::CadOptions options;
  options.max_edge = 0.1;  // small meshes: the reader, not the refinement, is under test
  try {
    isoquad::cad::readCadBytes("fuzz.step", std::string(reinterpret_cast<const char*>(data), size), options);
  } catch (const isoquad::MeshError&) {
  }
  return 0;
}
