#include "quads/quad_mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "util/atomic_file.h"

namespace isoquad {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

std::string lowerExtension(const std::string& path) {
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Adds one polygon given by 0-based indices; faces that are neither quads nor triangles are
// rejected: silently splitting them would change the family's connectivity.
void addFace(QuadMesh& m, const std::vector<long>& f, const std::string& path,
             const std::string& where) {
  for (long v : f)
    if (v < 0 || v >= static_cast<long>(m.positions.size()))
      fail(path, where + ": vertex index " + std::to_string(v + 1) + " out of range (" +
                     std::to_string(m.positions.size()) + " vertices so far)");
  if (f.size() == 4)
    m.quads.push_back({uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2]), uint32_t(f[3])});
  else if (f.size() == 3)
    m.triangles.push_back({uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2])});
  else
    fail(path, where + ": face with " + std::to_string(f.size()) +
                   " vertices (only quads and triangles are supported)");
}

QuadMesh readObj(const std::string& path) {
  const std::string text = readWholeFile(path);
  QuadMesh m;
  std::vector<long> face;
  long patch = -1;  // from the last "g patch_<id>" line (writeQuadMesh's patch groups)
  size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    const char* p = text.data() + pos;
    const char* e = text.data() + end;
    pos = end + 1;
    while (p < e && (*p == ' ' || *p == '\t')) ++p;
    if (p + 1 >= e) continue;
    const std::string where = "line " + std::to_string(line_no);
    if (p[0] == 'v' && (p[1] == ' ' || p[1] == '\t')) {
      std::array<double, 3> x{};
      const char* q = p + 2;
      for (int k = 0; k < 3; ++k) {
        char* next = nullptr;
        x[k] = std::strtod(q, &next);
        if (next == q || next > e) fail(path, where + ": vertex needs 3 coordinates");
        if (!std::isfinite(x[k])) fail(path, where + ": non-finite coordinate");
        q = next;
      }
      m.positions.push_back(x);
    } else if (p[0] == 'f' && (p[1] == ' ' || p[1] == '\t')) {
      face.clear();
      const char* q = p + 2;
      while (q < e) {
        while (q < e && (*q == ' ' || *q == '\t' || *q == '\r')) ++q;
        if (q >= e) break;
        char* next = nullptr;
        long v = std::strtol(q, &next, 10);
        if (next == q || v == 0) fail(path, where + ": bad face vertex index");
        // OBJ indices are 1-based; negative ones count back from the last vertex.
        face.push_back(v > 0 ? v - 1 : static_cast<long>(m.positions.size()) + v);
        q = next;
        while (q < e && *q != ' ' && *q != '\t' && *q != '\r') ++q;  // skip /vt/vn
      }
      addFace(m, face, path, where);
      if (face.size() == 4 && patch >= 0) m.quad_patch.push_back(uint32_t(patch));
    } else if (p[0] == 'g' && (p[1] == ' ' || p[1] == '\t')) {
      const std::string name(p + 2, e);
      char* next = nullptr;
      const long id = name.rfind("patch_", 0) == 0 ? std::strtol(name.c_str() + 6, &next, 10) : -1;
      patch = next && next != name.c_str() + 6 && id >= 0 ? id : -1;
    }
  }
  if (m.positions.empty()) fail(path, "no vertices");
  if (m.quad_patch.size() != m.quads.size()) m.quad_patch.clear();  // patches only when every quad has one
  return m;
}

// ---- PLY ----
enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

bool plyType(const std::string& s, PlyType& t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::I8},    {"int8", PlyType::I8},     {"uchar", PlyType::U8},
      {"uint8", PlyType::U8},   {"short", PlyType::I16},   {"int16", PlyType::I16},
      {"ushort", PlyType::U16}, {"uint16", PlyType::U16},  {"int", PlyType::I32},
      {"int32", PlyType::I32},  {"uint", PlyType::U32},    {"uint32", PlyType::U32},
      {"float", PlyType::F32},  {"float32", PlyType::F32}, {"double", PlyType::F64},
      {"float64", PlyType::F64}};
  for (auto& n : names)
    if (s == n.first) { t = n.second; return true; }
  return false;
}

size_t plySize(PlyType t) {
  switch (t) {
    case PlyType::I8: case PlyType::U8: return 1;
    case PlyType::I16: case PlyType::U16: return 2;
    case PlyType::I32: case PlyType::U32: case PlyType::F32: return 4;
    case PlyType::F64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::F32;
  bool is_list = false;
  PlyType count_type = PlyType::U8;
};
struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> props;
};

// Reads typed values from an ascii or binary body.
class PlyReader {
 public:
  PlyReader(const std::string& path, const std::string& body, int format)
      : path_(path), body_(body), format_(format) {}
  double next(PlyType t) {
    if (format_ == 0) {
      while (pos_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[pos_]))) ++pos_;
      if (pos_ >= body_.size()) fail(path_, "unexpected end of data");
      char* end = nullptr;
      double v = std::strtod(body_.c_str() + pos_, &end);
      if (end == body_.c_str() + pos_) fail(path_, "bad number in data");
      pos_ = static_cast<size_t>(end - body_.c_str());
      return v;
    }
    size_t n = plySize(t);
    if (pos_ + n > body_.size()) fail(path_, "unexpected end of binary data");
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if (format_ == 2) std::reverse(b, b + n);  // big endian file on a little endian host
    switch (t) {
      case PlyType::I8: { int8_t v; std::memcpy(&v, b, 1); return v; }
      case PlyType::U8: { uint8_t v; std::memcpy(&v, b, 1); return v; }
      case PlyType::I16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::U16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::I32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::U32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::F32: { float v; std::memcpy(&v, b, 4); return v; }
      case PlyType::F64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

 private:
  const std::string& path_;
  const std::string& body_;
  int format_;  // 0 ascii, 1 binary little endian, 2 binary big endian
  size_t pos_ = 0;
};

QuadMesh readPly(const std::string& path) {
  const std::string text = readWholeFile(path);
  std::istringstream header(text);
  std::string line;
  if (!std::getline(header, line) || line.compare(0, 3, "ply") != 0) fail(path, "not a PLY file");
  int format = -1;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (std::getline(header, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") {
      std::string f;
      ls >> f;
      format = f == "ascii" ? 0 : f == "binary_little_endian" ? 1 : f == "binary_big_endian" ? 2 : -1;
      if (format < 0) fail(path, "unknown PLY format '" + f + "'");
    } else if (word == "element") {
      PlyElement e;
      ls >> e.name >> e.count;
      if (!ls) fail(path, "bad element line '" + line + "'");
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) fail(path, "property before any element");
      PlyProperty p;
      std::string t;
      ls >> t;
      if (t == "list") {
        std::string ct, it;
        ls >> ct >> it >> p.name;
        p.is_list = true;
        if (!plyType(ct, p.count_type) || !plyType(it, p.type)) fail(path, "bad list property '" + line + "'");
      } else {
        ls >> p.name;
        if (!plyType(t, p.type)) fail(path, "unknown property type '" + t + "'");
      }
      elements.back().props.push_back(p);
    } else if (word == "end_header") {
      ended = true;
      break;
    }
  }
  if (!ended || format < 0) fail(path, "PLY header without format or end_header");
  const std::string body = text.substr(static_cast<size_t>(header.tellg()));
  PlyReader r(path, body, format);
  QuadMesh m;
  std::vector<long> face;
  for (const PlyElement& e : elements) {
    int ix = -1, iy = -1, iz = -1, iface = -1;
    for (size_t k = 0; k < e.props.size(); ++k) {
      const auto& n = e.props[k].name;
      if (n == "x") ix = int(k);
      if (n == "y") iy = int(k);
      if (n == "z") iz = int(k);
      if (e.props[k].is_list && (n == "vertex_indices" || n == "vertex_index")) iface = int(k);
    }
    const bool vertices = e.name == "vertex", faces = e.name == "face";
    if (vertices && (ix < 0 || iy < 0 || iz < 0)) fail(path, "vertex element without x, y, z");
    if (faces && iface < 0) fail(path, "face element without vertex_indices");
    for (size_t i = 0; i < e.count; ++i) {
      std::array<double, 3> x{};
      for (size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& p = e.props[k];
        if (p.is_list) {
          double c = r.next(p.count_type);
          if (c < 0 || c > 64) fail(path, e.name + " " + std::to_string(i) + ": bad list length");
          face.clear();
          for (int j = 0; j < int(c); ++j) face.push_back(static_cast<long>(r.next(p.type)));
          if (faces && int(k) == iface)
            addFace(m, face, path, "face " + std::to_string(i));
        } else {
          double v = r.next(p.type);
          if (vertices && (int(k) == ix || int(k) == iy || int(k) == iz)) {
            if (!std::isfinite(v)) fail(path, "vertex " + std::to_string(i) + ": non-finite coordinate");
            x[int(k) == ix ? 0 : int(k) == iy ? 1 : 2] = v;
          }
        }
      }
      if (vertices) m.positions.push_back(x);
    }
  }
  if (m.positions.empty()) fail(path, "no vertices");
  return m;
}

}  // namespace

QuadMesh readQuadMesh(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "obj") return readObj(path);
  if (ext == "ply") return readPly(path);
  fail(path, "unknown mesh format (expected .obj or .ply)");
}

void writeQuadMesh(const std::string& path, const QuadMesh& mesh) {
  const std::string ext = lowerExtension(path);
  if (ext != "obj" && ext != "ply") fail(path, "unknown mesh format (expected .obj or .ply)");
  AtomicFile file(path);
  FILE* f = std::fopen(file.temp().c_str(), "wb");
  if (!f) fail(path, std::string("cannot write: ") + std::strerror(errno));
  if (ext == "ply") {
    std::fprintf(f, "ply\nformat ascii 1.0\nelement vertex %zu\nproperty double x\nproperty double y\n"
                    "property double z\nelement face %zu\nproperty list uchar uint vertex_indices\nend_header\n",
                 mesh.positions.size(), mesh.quads.size() + mesh.triangles.size());
    for (const auto& p : mesh.positions) std::fprintf(f, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    for (const auto& q : mesh.quads) std::fprintf(f, "4 %u %u %u %u\n", q[0], q[1], q[2], q[3]);
    for (const auto& t : mesh.triangles) std::fprintf(f, "3 %u %u %u\n", t[0], t[1], t[2]);
  } else {
    for (const auto& p : mesh.positions) std::fprintf(f, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    // The layout patch of each quad as OBJ groups, so a ROM fitted from the files gets the
    // same Connectivity.quad_patch as one built from the meshes in memory.
    const bool patches = mesh.quad_patch.size() == mesh.quads.size();
    for (size_t i = 0; i < mesh.quads.size(); ++i) {
      if (patches && (i == 0 || mesh.quad_patch[i] != mesh.quad_patch[i - 1]))
        std::fprintf(f, "g patch_%u\n", mesh.quad_patch[i]);
      const auto& q = mesh.quads[i];
      std::fprintf(f, "f %u %u %u %u\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
    }
    if (patches && !mesh.triangles.empty()) std::fprintf(f, "g leftovers\n");
    for (const auto& t : mesh.triangles) std::fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
  }
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  if ((std::fclose(f) != 0) | !ok) fail(path, "write failed");
  file.commit();
}

}  // namespace isoquad
