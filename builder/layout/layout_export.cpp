#include "layout/layout_export.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>

#include "util/atomic_file.h"

namespace isoquad {

void writeLayoutObj(const QuadLayout& layout, const std::string& path) {
  AtomicFile file(path);
  std::ofstream out(file.temp());
  if (!out) throw LayoutError(path + ": cannot open for writing");
  out.precision(17);
  out << "# isoquad quad layout: " << layout.nodes.size() << " nodes, " << layout.arcs.size()
      << " arcs, " << layout.patches.size() << " patches\n";
  for (const LayoutNode& n : layout.nodes)
    out << "v " << n.position[0] << ' ' << n.position[1] << ' ' << n.position[2] << '\n';
  size_t next = layout.nodes.size() + 1;  // OBJ indices start at 1
  for (size_t a = 0; a < layout.arcs.size(); ++a) {
    const LayoutArc& arc = layout.arcs[a];
    for (const Vec3& p : arc.polyline) out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    out << "o arc" << a << "_n" << arc.count << '\n'
        << "g " << (arc.sharp ? "sharp" : arc.boundary ? "boundary" : "arcs") << '\n'
        << 'l';
    for (size_t k = 0; k < arc.polyline.size(); ++k) out << ' ' << next + k;
    out << '\n';
    next += arc.polyline.size();
  }
  out << "o nodes\ng nodes\n";
  for (size_t v = 0; v < layout.nodes.size(); ++v) out << "p " << v + 1 << '\n';
  out.close();
  if (!out) throw LayoutError(path + ": write failed");
  file.commit();
}

namespace {

// Appends float positions (or uint32 indices) to the one buffer, with a view and accessor.
int addAccessor(tinygltf::Model& m, const void* data, size_t bytes, size_t count, int type,
                int component, int target) {
  tinygltf::Buffer& buf = m.buffers[0];
  size_t offset = buf.data.size();
  buf.data.resize(offset + bytes);
  std::memcpy(buf.data.data() + offset, data, bytes);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = bytes;
  view.target = target;
  m.bufferViews.push_back(view);
  tinygltf::Accessor acc;
  acc.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
  acc.componentType = component;
  acc.count = count;
  acc.type = type;
  m.accessors.push_back(acc);
  return static_cast<int>(m.accessors.size()) - 1;
}

int addPositions(tinygltf::Model& m, const std::vector<float>& xyz) {
  int a = addAccessor(m, xyz.data(), xyz.size() * sizeof(float), xyz.size() / 3,
                      TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
  std::vector<double> lo(3, std::numeric_limits<double>::max()), hi(3, -lo[0]);
  for (size_t i = 0; i < xyz.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], double(xyz[i]));
    hi[i % 3] = std::max(hi[i % 3], double(xyz[i]));
  }
  m.accessors[a].minValues = lo;
  m.accessors[a].maxValues = hi;
  return a;
}

int addMaterial(tinygltf::Model& m, const char* name, std::vector<double> rgba) {
  tinygltf::Material mat;
  mat.name = name;
  mat.pbrMetallicRoughness.baseColorFactor = std::move(rgba);
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
  m.materials.push_back(mat);
  return static_cast<int>(m.materials.size()) - 1;
}

}  // namespace

void writeLayoutGltf(const QuadLayout& layout, const std::string& path) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "isoquad layout export";
  m.extensionsUsed.push_back("KHR_materials_unlit");
  m.buffers.resize(1);
  tinygltf::Mesh mesh;
  mesh.name = "quad layout";

  // Arcs by kind: each kind one LINES primitive with its own vertices.
  const char* kind_name[3] = {"arcs", "sharp", "boundary"};
  std::vector<std::vector<double>> kind_color = {{0, 0, 0, 1}, {0.9, 0.1, 0.1, 1}, {0.1, 0.3, 0.9, 1}};
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<float> xyz;
    std::vector<uint32_t> lines;
    for (const LayoutArc& arc : layout.arcs) {
      int k = arc.sharp ? 1 : arc.boundary ? 2 : 0;
      if (k != kind || arc.polyline.size() < 2) continue;
      uint32_t base = static_cast<uint32_t>(xyz.size() / 3);
      for (const Vec3& p : arc.polyline)
        for (int c = 0; c < 3; ++c) xyz.push_back(static_cast<float>(p[c]));
      for (uint32_t i = 0; i + 1 < arc.polyline.size(); ++i) {
        lines.push_back(base + i);
        lines.push_back(base + i + 1);
      }
    }
    if (lines.empty()) continue;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_LINE;
    prim.attributes["POSITION"] = addPositions(m, xyz);
    prim.indices = addAccessor(m, lines.data(), lines.size() * sizeof(uint32_t), lines.size(),
                               TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    prim.material = addMaterial(m, kind_name[kind], kind_color[kind]);
    mesh.primitives.push_back(prim);
  }
  for (int irregular = 0; irregular < 2; ++irregular) {
    std::vector<float> xyz;
    for (const LayoutNode& n : layout.nodes)
      if (n.irregular == bool(irregular))
        for (int c = 0; c < 3; ++c) xyz.push_back(static_cast<float>(n.position[c]));
    if (xyz.empty()) continue;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_POINTS;
    prim.attributes["POSITION"] = addPositions(m, xyz);
    prim.material = irregular ? addMaterial(m, "irregular nodes", {1.0, 0.5, 0.0, 1})
                              : addMaterial(m, "nodes", {0.2, 0.2, 0.2, 1});
    mesh.primitives.push_back(prim);
  }
  if (mesh.primitives.empty()) throw LayoutError(path + ": the layout has nothing to draw");
  // Each view's data is 4-byte aligned already (float and uint32 only).
  m.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  const bool glb = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  tinygltf::TinyGLTF writer;
  AtomicFile file(path);
  if (!writer.WriteGltfSceneToFile(&m, file.temp(), true, true, !glb, glb))
    throw LayoutError(path + ": cannot write the glTF file");
  file.commit();
}

void writeLayoutLines(const QuadLayout& layout, const std::string& path) {
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".obj") == 0) writeLayoutObj(layout, path);
  else writeLayoutGltf(layout, path);
}

}  // namespace isoquad
