#include "layout/layout_json.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "util/atomic_file.h"

namespace isoquad {
namespace {

using nlohmann::json;

constexpr int kVersion = 1;

json point(const Vec3& p) { return json::array({p[0], p[1], p[2]}); }

// Reading with the path of the field in every message.
struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw LayoutError(source + ": " + where + ": " + what);
  }
  const json& field(const json& obj, const char* key, const std::string& where) const {
    if (!obj.is_object()) fail(where, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(where, std::string("missing \"") + key + "\"");
    return *it;
  }
  int integer(const json& obj, const char* key, const std::string& where) const {
    const json& v = field(obj, key, where);
    if (!v.is_number_integer()) fail(where + "." + key, "expected an integer");
    return v.get<int>();
  }
  bool flag(const json& obj, const char* key, const std::string& where) const {
    auto it = obj.find(key);
    if (it == obj.end()) return false;
    if (!it->is_boolean()) fail(where + "." + key, "expected true or false");
    return it->get<bool>();
  }
  double number(const json& v, const std::string& where) const {
    if (!v.is_number()) fail(where, "expected a number");
    return v.get<double>();
  }
  Vec3 vec3(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 3) fail(where, "expected [x, y, z]");
    return Vec3(number(v[0], where), number(v[1], where), number(v[2], where));
  }
  const json& array(const json& obj, const char* key, const std::string& where) const {
    const json& v = field(obj, key, where);
    if (!v.is_array()) fail(where + "." + key, "expected an array");
    return v;
  }
};

}  // namespace

json layoutToJson(const QuadLayout& layout) {
  json nodes = json::array(), arcs = json::array(), patches = json::array();
  for (const LayoutNode& n : layout.nodes) {
    json j = {{"p", point(n.position)}, {"valence", n.valence}, {"sharp", n.on_sharp},
              {"boundary", n.on_boundary}, {"irregular", n.irregular}};
    if (n.location) {
      j["face"] = n.location->face;
      j["bary"] = n.location->bary;
    }
    nodes.push_back(std::move(j));
  }
  for (const LayoutArc& a : layout.arcs) {
    json poly = json::array();
    for (const Vec3& p : a.polyline) poly.push_back(point(p));
    arcs.push_back({{"from", a.from}, {"to", a.to}, {"count", a.count}, {"sharp", a.sharp},
                    {"boundary", a.boundary}, {"polyline", std::move(poly)}});
  }
  for (const LayoutPatch& p : layout.patches) {
    json sides = json::array();
    for (const PatchSide& s : p.sides) sides.push_back({{"arc", s.arc}, {"forward", s.forward}});
    json j = {{"id", p.id}, {"sides", std::move(sides)}};
    if (!p.faces.empty()) j["faces"] = p.faces;
    patches.push_back(std::move(j));
  }
  return {{"format", "isoquad-layout"}, {"version", kVersion}, {"nodes", std::move(nodes)},
          {"arcs", std::move(arcs)},    {"patches", std::move(patches)}};
}

QuadLayout layoutFromJson(const json& doc, const std::string& source) {
  Reader r{source};
  const json& format = r.field(doc, "format", "document");
  if (format != "isoquad-layout") r.fail("format", "not an isoquad layout (\"isoquad-layout\")");
  int version = r.integer(doc, "version", "document");
  if (version != kVersion)
    r.fail("version", "version " + std::to_string(version) + " is not supported (expected " +
                          std::to_string(kVersion) + ")");
  QuadLayout layout;
  const json& nodes = r.array(doc, "nodes", "document");
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string where = "nodes[" + std::to_string(i) + "]";
    const json& j = nodes[i];
    LayoutNode n;
    n.position = r.vec3(r.field(j, "p", where), where + ".p");
    n.valence = r.integer(j, "valence", where);
    n.on_sharp = r.flag(j, "sharp", where);
    n.on_boundary = r.flag(j, "boundary", where);
    n.irregular = r.flag(j, "irregular", where);
    if (j.contains("face")) {
      FaceLocation loc;
      loc.face = r.integer(j, "face", where);
      const json& b = r.field(j, "bary", where);
      Vec3 bary = r.vec3(b, where + ".bary");
      loc.bary = {bary[0], bary[1], bary[2]};
      n.location = loc;
    }
    layout.nodes.push_back(n);
  }
  const json& arcs = r.array(doc, "arcs", "document");
  for (size_t i = 0; i < arcs.size(); ++i) {
    const std::string where = "arcs[" + std::to_string(i) + "]";
    const json& j = arcs[i];
    LayoutArc a;
    a.from = r.integer(j, "from", where);
    a.to = r.integer(j, "to", where);
    a.count = r.integer(j, "count", where);
    a.sharp = r.flag(j, "sharp", where);
    a.boundary = r.flag(j, "boundary", where);
    const json& poly = r.array(j, "polyline", where);
    for (size_t k = 0; k < poly.size(); ++k)
      a.polyline.push_back(r.vec3(poly[k], where + ".polyline[" + std::to_string(k) + "]"));
    layout.arcs.push_back(std::move(a));
  }
  const json& patches = r.array(doc, "patches", "document");
  for (size_t i = 0; i < patches.size(); ++i) {
    const std::string where = "patches[" + std::to_string(i) + "]";
    const json& j = patches[i];
    LayoutPatch p;
    p.id = r.integer(j, "id", where);
    const json& sides = r.array(j, "sides", where);
    if (sides.size() != 4) r.fail(where + ".sides", "a patch has exactly 4 sides");
    for (int k = 0; k < 4; ++k) {
      const std::string w = where + ".sides[" + std::to_string(k) + "]";
      p.sides[k].arc = r.integer(sides[k], "arc", w);
      const json& f = r.field(sides[k], "forward", w);
      if (!f.is_boolean()) r.fail(w + ".forward", "expected true or false");
      p.sides[k].forward = f.get<bool>();
    }
    if (j.contains("faces")) {
      const json& faces = r.array(j, "faces", where);
      for (const json& f : faces) {
        if (!f.is_number_integer()) r.fail(where + ".faces", "expected face indices");
        p.faces.push_back(f.get<int>());
      }
    }
    layout.patches.push_back(std::move(p));
  }
  return layout;
}

void saveLayoutJson(const QuadLayout& layout, const std::string& path) {
  const std::string text = layoutToJson(layout).dump(1) + '\n';
  writeFileAtomically(path, text.data(), text.size());
}

QuadLayout loadLayoutJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LayoutError(path + ": cannot open the layout file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw LayoutError(path + ": not valid JSON: " + e.what());
  }
  return layoutFromJson(doc, path);
}

}  // namespace isoquad
