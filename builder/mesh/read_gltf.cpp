// glTF / GLB through tinygltf (the compiled TinyGLTF library; no implementation macro here).
// Every accessor is bounds-checked against its buffer before reading: files are untrusted.
#include <Eigen/Geometry>
#include <cstring>
#include <functional>

#include <tiny_gltf.h>

#include "mesh/mesh_error.h"
#include "mesh/read_formats.h"

namespace isoquad::detail {
namespace {

// Images are irrelevant to geometry: skip decoding them (faster, and fewer parsers exposed).
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
  return true;
}

Eigen::Matrix4d nodeMatrix(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = n.matrix[i];  // column-major
    return m;
  }
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  if (n.translation.size() == 3) a.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)
    a.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized());
  if (n.scale.size() == 3) a.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
  return a.matrix();
}

class GltfReader {
 public:
  GltfReader(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  PolygonSoup read() {
    std::vector<bool> on_stack(model_.nodes.size(), false);
    if (!model_.scenes.empty()) {
      int s = model_.defaultScene >= 0 && size_t(model_.defaultScene) < model_.scenes.size()
                  ? model_.defaultScene : 0;
      for (int n : model_.scenes[s].nodes) visit(n, Eigen::Matrix4d::Identity(), on_stack);
    } else {
      for (size_t m = 0; m < model_.meshes.size(); ++m) addMesh(int(m), Eigen::Matrix4d::Identity());
    }
    if (soup_.faces.empty()) throw MeshError(path_, "no triangles in any glTF mesh primitive");
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw MeshError(path_, what); }

  void visit(int n, const Eigen::Matrix4d& parent, std::vector<bool>& on_stack) {
    if (n < 0 || size_t(n) >= model_.nodes.size()) fail("scene refers to node " + std::to_string(n) + " which does not exist");
    if (on_stack[n]) fail("node " + std::to_string(n) + " is its own ancestor (cycle in the node tree)");
    on_stack[n] = true;
    const auto& node = model_.nodes[n];
    Eigen::Matrix4d m = parent * nodeMatrix(node);
    if (node.mesh >= 0) addMesh(node.mesh, m);
    for (int c : node.children) visit(c, m, on_stack);
    on_stack[n] = false;
  }

  // Returns a pointer to element 0 of accessor `a` and its stride, after checking bounds.
  const unsigned char* view(int a, size_t elem_size, size_t& count, size_t& stride,
                            const char* what) const {
    if (a < 0 || size_t(a) >= model_.accessors.size()) fail(std::string(what) + " accessor " + std::to_string(a) + " does not exist");
    const auto& acc = model_.accessors[a];
    if (acc.sparse.isSparse) fail(std::string(what) + " accessor " + std::to_string(a) + " is sparse (not supported)");
    if (acc.bufferView < 0 || size_t(acc.bufferView) >= model_.bufferViews.size())
      fail(std::string(what) + " accessor " + std::to_string(a) + " has no valid bufferView");
    const auto& bv = model_.bufferViews[acc.bufferView];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size())
      fail("bufferView " + std::to_string(acc.bufferView) + " refers to a missing buffer");
    const auto& buf = model_.buffers[bv.buffer].data;
    count = acc.count;
    stride = bv.byteStride ? bv.byteStride : elem_size;
    const size_t begin = bv.byteOffset + acc.byteOffset;
    const bool fits = bv.byteOffset <= buf.size() && bv.byteLength <= buf.size() - bv.byteOffset &&
                      acc.byteOffset <= bv.byteLength &&
                      (count == 0 || (stride >= elem_size && (count - 1) <= (bv.byteLength - acc.byteOffset) / stride &&
                                      (count - 1) * stride + elem_size <= bv.byteLength - acc.byteOffset));
    if (!fits)
      fail(std::string(what) + " accessor " + std::to_string(a) + " (" + std::to_string(count) +
           " elements) runs past the end of its buffer (" + std::to_string(buf.size()) + " bytes): truncated file?");
    return buf.data() + begin;
  }

  void addMesh(int mesh_index, const Eigen::Matrix4d& m) {
    if (size_t(mesh_index) >= model_.meshes.size()) fail("node refers to mesh " + std::to_string(mesh_index) + " which does not exist");
    const auto& mesh = model_.meshes[mesh_index];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const auto& prim = mesh.primitives[p];
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
        continue;  // points and lines carry no surface
      auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) fail("mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p) + " has no POSITION");
      const std::string where = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
      if (pos->second < 0 || size_t(pos->second) >= model_.accessors.size())
        fail(where + ": POSITION accessor " + std::to_string(pos->second) + " does not exist");
      const auto& pacc = model_.accessors[pos->second];
      if (pacc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || pacc.type != TINYGLTF_TYPE_VEC3)
        fail("mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p) + ": POSITION must be a float VEC3 accessor");
      size_t nv, stride;
      const unsigned char* src = view(pos->second, 12, nv, stride, "POSITION");
      const int base = int(soup_.points.size());
      for (size_t i = 0; i < nv; ++i) {
        float c[3];
        std::memcpy(c, src + i * stride, 12);
        Eigen::Vector4d q = m * Eigen::Vector4d(c[0], c[1], c[2], 1.0);
        soup_.points.emplace_back(q[0], q[1], q[2]);
      }
      std::vector<size_t> idx;
      if (prim.indices >= 0) {
        if (size_t(prim.indices) >= model_.accessors.size())
          fail(where + ": indices accessor " + std::to_string(prim.indices) + " does not exist");
        const auto& iacc = model_.accessors[prim.indices];
        size_t size = iacc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1
                    : iacc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                    : iacc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4 : 0;
        if (!size || iacc.type != TINYGLTF_TYPE_SCALAR) fail("indices accessor " + std::to_string(prim.indices) + " is not an unsigned scalar");
        size_t ni, istride;
        const unsigned char* is = view(prim.indices, size, ni, istride, "indices");
        idx.resize(ni);
        for (size_t i = 0; i < ni; ++i) {
          uint32_t v = 0;
          std::memcpy(&v, is + i * istride, size);  // little-endian, as glTF requires
          if (v >= nv) fail("mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p) + ": index " +
                            std::to_string(v) + " at position " + std::to_string(i) + " exceeds its " + std::to_string(nv) + " vertices");
          idx[i] = v;
        }
      } else {
        idx.resize(nv);
        for (size_t i = 0; i < nv; ++i) idx[i] = i;
      }
      auto tri = [&](size_t a, size_t b, size_t c) {
        soup_.faces.push_back({base + int(a), base + int(b), base + int(c)});
      };
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (size_t i = 0; i + 2 < idx.size(); i += 3) tri(idx[i], idx[i + 1], idx[i + 2]);
      } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < idx.size(); ++i)
          i % 2 ? tri(idx[i + 1], idx[i], idx[i + 2]) : tri(idx[i], idx[i + 1], idx[i + 2]);
      } else {
        for (size_t i = 1; i + 1 < idx.size(); ++i) tri(idx[0], idx[i], idx[i + 1]);
      }
    }
  }

  const std::string& path_;
  const tinygltf::Model& model_;
  PolygonSoup soup_;
};

}  // namespace

PolygonSoup readGltf(const std::string& path, bool binary) {
  fileSize(path);  // a clear "cannot open" before tinygltf's own message
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(ignoreImage, nullptr);
  std::string err, warn;
  bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                   : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw MeshError(path, std::string("unreadable ") + (binary ? "GLB" : "glTF") + " file: " +
                              (err.empty() ? "parser gave up" : err));
  }
  return GltfReader(path, model).read();
}

}  // namespace isoquad::detail
