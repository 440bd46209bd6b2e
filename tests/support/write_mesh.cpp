// Mesh writers for CLI and reader tests: OpenMesh for OBJ/OFF/PLY, our own STL (so tests know
// exactly what bytes the reader sees) and tinygltf for glTF/GLB.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include <tiny_gltf.h>

#include "support/shapes.h"

namespace isoquad::test {
namespace {

std::string extensionOf(const std::string& path) {
  auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Vec3 faceNormal(const TriMesh& m, TriMesh::FaceHandle f, Vec3 p[3]) {
  int i = 0;
  for (auto vh : m.fv_range(f)) p[i++] = m.point(vh);
  Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
  double len = n.norm();
  return len > 0 ? n / len : n;
}

bool writeStl(const TriMesh& m, const std::string& path, bool binary) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  Vec3 p[3];
  if (!binary) {
    out.precision(17);
    out << "solid isoquad\n";
    for (auto f : m.faces()) {
      Vec3 n = faceNormal(m, f, p);
      out << " facet normal " << n[0] << " " << n[1] << " " << n[2] << "\n  outer loop\n";
      for (auto& q : p) out << "   vertex " << q[0] << " " << q[1] << " " << q[2] << "\n";
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid isoquad\n";
    return bool(out);
  }
  char header[80] = "isoquad test fixture";
  out.write(header, 80);
  uint32_t count = static_cast<uint32_t>(m.n_faces());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (auto f : m.faces()) {
    Vec3 n = faceNormal(m, f, p);
    float rec[12];
    for (int a = 0; a < 3; ++a) rec[a] = static_cast<float>(n[a]);
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) rec[3 + 3 * v + a] = static_cast<float>(p[v][a]);
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  return bool(out);
}

bool writeGltf(const TriMesh& m, const std::string& path, bool glb) {
  std::vector<float> pos;
  std::vector<uint32_t> idx;
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (auto vh : m.vertices())
    for (int a = 0; a < 3; ++a) {
      float c = static_cast<float>(m.point(vh)[a]);
      pos.push_back(c);
      lo[a] = std::min(lo[a], c);
      hi[a] = std::max(hi[a], c);
    }
  for (auto f : m.faces())
    for (auto vh : m.fv_range(f)) idx.push_back(static_cast<uint32_t>(vh.idx()));

  tinygltf::Model model;
  tinygltf::Buffer buffer;
  buffer.data.resize(pos.size() * 4 + idx.size() * 4);
  std::memcpy(buffer.data.data(), pos.data(), pos.size() * 4);
  std::memcpy(buffer.data.data() + pos.size() * 4, idx.data(), idx.size() * 4);
  model.buffers.push_back(buffer);
  tinygltf::BufferView vpos, vidx;
  vpos.buffer = 0;
  vpos.byteLength = pos.size() * 4;
  vpos.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  vidx.buffer = 0;
  vidx.byteOffset = pos.size() * 4;
  vidx.byteLength = idx.size() * 4;
  vidx.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
  model.bufferViews = {vpos, vidx};
  tinygltf::Accessor apos, aidx;
  apos.bufferView = 0;
  apos.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  apos.count = m.n_vertices();
  apos.type = TINYGLTF_TYPE_VEC3;
  apos.minValues = {lo[0], lo[1], lo[2]};
  apos.maxValues = {hi[0], hi[1], hi[2]};
  aidx.bufferView = 1;
  aidx.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  aidx.count = idx.size();
  aidx.type = TINYGLTF_TYPE_SCALAR;
  model.accessors = {apos, aidx};
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = 0;
  prim.indices = 1;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(prim);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.asset.version = "2.0";
  tinygltf::TinyGLTF writer;
  return writer.WriteGltfSceneToFile(&model, path, false, true, !glb, glb);
}

}  // namespace

bool writeMesh(const TriMesh& mesh, const std::string& path, bool binary) {
  const std::string ext = extensionOf(path);
  if (ext == "stl") return writeStl(mesh, path, binary);
  if (ext == "glb" || ext == "gltf") return writeGltf(mesh, path, ext == "glb");
  OpenMesh::IO::Options opt;
  if (binary && (ext == "ply" || ext == "off")) opt += OpenMesh::IO::Options::Binary;
  // OpenMesh writes float precision by default; tests compare topology, not digits.
  return OpenMesh::IO::write_mesh(mesh, path, opt, 17);
}

bool writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bool(out);
}

PolygonSoup soupOf(const TriMesh& m) {
  PolygonSoup s;
  for (auto v : m.vertices()) s.points.push_back(m.point(v));
  for (auto f : m.faces()) {
    std::vector<int> fv;
    for (auto v : m.fv_range(f)) fv.push_back(v.idx());
    s.faces.push_back(fv);
  }
  return s;
}

}  // namespace isoquad::test
