// OBJ and binary PLY through OpenMesh's parsers (ASCII PLY: own body reader below).
// OpenMesh's importer would build connectivity and quietly duplicate vertices of faces it
// cannot add (non-manifold, flipped); this importer records the faces exactly as the file lists them so the checks can report those defects.
#include <fstream>
#include <sstream>

#include "mesh/mesh_error.h"
#include "mesh/read_formats.h"

namespace isoquad::detail {
namespace {

struct PlainTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using ScratchMesh = OpenMesh::PolyMesh_ArrayKernelT<PlainTraits>;

class SoupImporter : public OpenMesh::IO::ImporterT<ScratchMesh> {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using VHandles = std::vector<VertexHandle>;

  SoupImporter(ScratchMesh& scratch, PolygonSoup& soup) : ImporterT(scratch), soup_(soup) {}

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return add_vertex(OpenMesh::Vec3d(p)); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    soup_.points.emplace_back(p[0], p[1], p[2]);
    return ImporterT::add_vertex(p);
  }
  VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3d(0, 0, 0)); }
  // The PLY parser adds vertices first and sets positions after (in float: OpenMesh's
  // importer interface has no double overload here, so PLY doubles arrive rounded to float).
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.idx() >= 0 && size_t(vh.idx()) < soup_.points.size()) soup_.points[vh.idx()] = Vec3(p[0], p[1], p[2]);
  }
  FaceHandle add_face(const VHandles& indices) override {
    std::vector<int> face;
    face.reserve(indices.size());
    for (auto vh : indices) {
      if (vh.idx() < 0 || size_t(vh.idx()) >= soup_.points.size()) {
        if (bad_faces_++ == 0) first_bad_ = {soup_.faces.size() + bad_faces_ - 1, vh.idx()};
        return FaceHandle();
      }
      face.push_back(vh.idx());
    }
    if (face.size() < 3) {
      ++short_faces_;
      return FaceHandle();
    }
    soup_.faces.push_back(std::move(face));
    return FaceHandle();  // no connectivity is built: per-face attributes are not needed
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  // Per-face and per-halfedge attributes would address faces that do not exist: ignore them.
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void reserve(unsigned int, unsigned int, unsigned int) override {}  // counts are untrusted

  size_t bad_faces_ = 0, short_faces_ = 0;
  std::pair<size_t, int> first_bad_{0, 0};

 private:
  PolygonSoup& soup_;
};

// Checks a PLY header strictly before OpenMesh sees the file: OpenMesh's PLY parser looped
// forever on some corrupted headers and trusts 32-bit list counts (found by the fuzz test).
// Returns the vertex and face counts and fills `layout` (for the ASCII body reader).
struct PlyProperty {
  std::string name;
  bool list = false;
};
struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};
struct PlyLayout {
  bool ascii = false;
  std::streamoff body = 0;  // byte offset of the body
  std::vector<PlyElement> elements;
};

void checkPlyHeader(const std::string& path, size_t size, long& nv, long& nf, PlyLayout& layout) {
  std::ifstream in(path, std::ios::binary);
  nv = nf = -1;
  std::string line, element;
  size_t line_no = 0;
  bool ended = false, x = false, y = false, z = false;
  auto fail = [&](const std::string& what) {
    throw MeshError(path, "PLY header line " + std::to_string(line_no) + ": " + what);
  };
  static const char* kTypes[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                 "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  auto known = [](const std::string& t) {
    for (const char* k : kTypes)
      if (t == k) return true;
    return false;
  };
  while (line_no < 1000 && std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > 1000) fail("line too long");
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    if (line_no == 1) {
      if (kw != "ply") fail("not a PLY file (no 'ply' magic)");
      continue;
    }
    if (line_no == 2) {
      std::string fmt, ver;
      ls >> fmt >> ver;
      if (kw != "format" || (fmt != "ascii" && fmt != "binary_little_endian" && fmt != "binary_big_endian"))
        fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      layout.ascii = fmt == "ascii";
      continue;
    }
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "end_header") {
      ended = true;
      layout.body = in.tellg();
      break;
    }
    if (kw == "element") {
      std::string name, count;
      if (!(ls >> name >> count)) fail("element needs a name and a count");
      char* end = nullptr;
      long n = std::strtol(count.c_str(), &end, 10);
      if (*end != '\0' || n < 0) fail("element " + name + ": bad count '" + count + "'");
      element = name;
      layout.elements.push_back({name, n, {}});
      if (name == "vertex") nv = n;
      if (name == "face") nf = n;
    } else if (kw == "property") {
      if (element.empty()) fail("property before any element");
      std::string type, a, b;
      ls >> type;
      if (type == "list") {
        ls >> a >> b;
        if (!known(a) || !known(b)) fail("unknown list property types '" + a + " " + b + "'");
        if (element == "face" && a != "uchar" && a != "char" && a != "uint8" && a != "int8" && a != "ushort" &&
            a != "short" && a != "uint16" && a != "int16")
          fail("face list count type '" + a + "' not supported (8 or 16-bit counts only)");
        ls >> type;
        layout.elements.back().properties.push_back({type, true});
      } else {
        if (!known(type)) fail("unknown property type '" + type + "'");
        ls >> a;
        if (element == "vertex") x |= a == "x", y |= a == "y", z |= a == "z";
        layout.elements.back().properties.push_back({a, false});
      }
    } else {
      fail("unexpected keyword '" + kw + "'");
    }
  }
  if (!ended) throw MeshError(path, "truncated or corrupt PLY header: no end_header");
  if (nv < 0 || nf < 0) throw MeshError(path, "PLY header lacks a vertex or face element");
  if (!(x && y && z)) throw MeshError(path, "PLY vertex element lacks x, y or z");
  if (size_t(nv) + size_t(nf) > size)
    throw MeshError(path, "truncated or corrupt: header claims " + std::to_string(nv) + " vertices and " +
                              std::to_string(nf) + " faces but the file has only " + std::to_string(size) + " bytes");
}

// The ASCII PLY body, read by us: OpenMesh's ASCII parser trusts list counts as written
// (a corrupted "-5" became 4 billion). Every count is checked against the line's length.
PolygonSoup readPlyAscii(const std::string& path, const PlyLayout& layout) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(layout.body);
  PolygonSoup soup;
  std::string line, tok;
  size_t row = 0;
  auto fail = [&](const std::string& what) {
    throw MeshError(path, "PLY body row " + std::to_string(row) + ": " + what);
  };
  auto number = [&](std::istringstream& ls, const std::string& what) {
    if (!(ls >> tok)) fail("missing " + what);
    char* end = nullptr;
    double d = std::strtod(tok.c_str(), &end);
    if (*end != '\0') fail("'" + tok + "' is not a number (" + what + ")");
    return d;
  };
  for (const auto& el : layout.elements) {
    for (long i = 0; i < el.count; ++i) {
      ++row;
      if (!std::getline(in, line))
        throw MeshError(path, "truncated PLY: element " + el.name + " has " + std::to_string(i) + " of " +
                                  std::to_string(el.count) + " rows");
      std::istringstream ls(line);
      Vec3 p(0, 0, 0);
      for (const auto& prop : el.properties) {
        if (!prop.list) {
          double d = number(ls, prop.name);
          if (el.name == "vertex") {
            if (prop.name == "x") p[0] = d;
            if (prop.name == "y") p[1] = d;
            if (prop.name == "z") p[2] = d;
          }
          continue;
        }
        double n = number(ls, prop.name + " count");
        if (n < 0 || n != double(long(n)) || n > double(line.size())) fail("bad list count '" + tok + "'");
        std::vector<int> face;
        for (long k = 0; k < long(n); ++k) {
          double v = number(ls, prop.name + " entry");
          face.push_back(int(v));
          if (el.name == "face" && (prop.name == "vertex_indices" || prop.name == "vertex_index") &&
              (v < 0 || v >= double(soup.points.size()) || v != double(long(v))))
            fail("face " + std::to_string(i) + " uses vertex '" + tok + "', the file has " +
                 std::to_string(soup.points.size()) + " vertices");
        }
        if (el.name == "face" && (prop.name == "vertex_indices" || prop.name == "vertex_index")) {
          if (face.size() < 3) fail("face " + std::to_string(i) + " has fewer than 3 vertices");
          soup.faces.push_back(std::move(face));
        }
      }
      if (el.name == "vertex") soup.points.push_back(p);
    }
  }
  return soup;
}

}  // namespace

PolygonSoup readWithOpenMesh(const std::string& path, const std::string& ext) {
  const size_t size = fileSize(path);
  long nv = -1, nf = -1;
  PlyLayout layout;
  if (ext == "ply") {
    checkPlyHeader(path, size, nv, nf, layout);
    if (layout.ascii) {
      PolygonSoup soup = readPlyAscii(path, layout);
      if (soup.faces.empty()) throw MeshError(path, "no faces in the file");
      return soup;
    }
  }
  PolygonSoup soup;
  ScratchMesh scratch;
  SoupImporter importer(scratch, soup);
  OpenMesh::IO::Options opt;
  bool ok = false;
  // OpenMesh's parsers print to omerr; our messages replace theirs.
  omerr().disable();
  omlog().disable();
  try {
    ok = OpenMesh::IO::IOManager().read(path, importer, opt);
  } catch (const std::exception& e) {
    omerr().enable();
    throw MeshError(path, std::string("unreadable ") + ext + " file: " + e.what());
  }
  omerr().enable();
  if (!ok) throw MeshError(path, "unreadable or malformed " + ext + " file (the parser gave up)");
  if (importer.bad_faces_)
    throw MeshError(path, std::to_string(importer.bad_faces_) +
                              " faces use vertex indices outside the file's " +
                              std::to_string(soup.points.size()) + " vertices, e.g. face " +
                              std::to_string(importer.first_bad_.first) + " uses index " +
                              std::to_string(importer.first_bad_.second));
  if (importer.short_faces_)
    throw MeshError(path, std::to_string(importer.short_faces_) + " faces have fewer than 3 vertices");
  if (nf >= 0 && soup.faces.size() < size_t(nf))
    throw MeshError(path, "truncated: header says " + std::to_string(nf) + " faces, read " +
                              std::to_string(soup.faces.size()));
  if (nv >= 0 && soup.points.size() < size_t(nv))
    throw MeshError(path, "truncated: header says " + std::to_string(nv) + " vertices, read " +
                              std::to_string(soup.points.size()));
  if (soup.faces.empty()) throw MeshError(path, "no faces in the file");
  return soup;
}

}  // namespace isoquad::detail
