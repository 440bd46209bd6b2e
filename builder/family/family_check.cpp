#include "family/family_check.h"

#include "mesh/mesh_error.h"

namespace isoquad {

bool FamilyReport::consistent() const {
  for (const auto& i : instances)
    if (!i.ok()) return false;
  return !instances.empty();
}

FamilySignature signatureOf(const MeshSummary& s) {
  FamilySignature g;
  g.components = s.topology.components;
  g.euler = s.topology.euler;
  g.genus = s.topology.genus;
  g.boundaries = s.topology.boundaries.size();
  g.corners = s.features.corners.size();
  g.curves = s.features.curves.size();
  for (const auto& c : s.features.curves) g.closed_curves += c.closed;
  g.corner_degrees = s.features.corner_degrees;
  return g;
}

std::vector<std::string> signatureDifferences(const FamilySignature& ref, const FamilySignature& o) {
  std::vector<std::string> out;
  auto cmp = [&](const char* what, long a, long b) {
    if (a != b) out.push_back(std::string(what) + " " + std::to_string(b) + ", reference has " + std::to_string(a));
  };
  cmp("components", ref.components, o.components);
  cmp("euler characteristic", ref.euler, o.euler);
  cmp("genus", ref.genus, o.genus);
  cmp("boundary loops", long(ref.boundaries), long(o.boundaries));
  cmp("feature corners", long(ref.corners), long(o.corners));
  cmp("feature curves", long(ref.curves), long(o.curves));
  cmp("closed feature curves", long(ref.closed_curves), long(o.closed_curves));
  if (ref.corner_degrees != o.corner_degrees) {
    auto text = [](const std::map<int, size_t>& m) {
      std::string s;
      for (const auto& [d, n] : m) s += (s.empty() ? "" : ", ") + std::to_string(n) + "x degree " + std::to_string(d);
      return s.empty() ? std::string("none") : s;
    };
    out.push_back("corner degrees {" + text(o.corner_degrees) + "}, reference has {" + text(ref.corner_degrees) + "}");
  }
  return out;
}

FamilyReport checkFamily(const std::string& csv_path, const InspectOptions& options, Progress& progress) {
  FamilyReport r;
  r.table = readParamsCsv(csv_path);
  FamilySignature ref;
  const size_t n = r.table.instances.size();
  for (size_t i = 0; i < n; ++i) {
    InstanceReport ir;
    ir.instance = r.table.instances[i];
    progress.report("inspect", i + 1, n, ir.instance.mesh_cell);
    try {
      ir.summary = inspectMesh(ir.instance.mesh, options);
    } catch (const MeshError& e) {
      ir.error = e.what();
    }
    if (ir.error.empty() && ir.summary.analysed) {
      FamilySignature sig = signatureOf(ir.summary);
      if (r.reference < 0) {
        r.reference = int(i);
        ref = sig;
      } else {
        ir.differences = signatureDifferences(ref, sig);
      }
    }
    r.instances.push_back(std::move(ir));
  }
  progress.done("inspect", std::to_string(n) + " instances");
  return r;
}

nlohmann::json toJson(const FamilyReport& r) {
  using nlohmann::json;
  json j;
  j["family"] = r.table.csv_path;
  j["parameters"] = r.table.parameter_names;
  j["reference"] = r.reference < 0 ? json(nullptr) : json(r.table.instances[r.reference].mesh_cell);
  j["consistent"] = r.consistent();
  json list = json::array();
  for (const auto& i : r.instances) {
    json e;
    e["mesh"] = i.instance.mesh_cell;
    e["row"] = i.instance.row;
    json params = json::object();
    for (size_t k = 0; k < r.table.parameter_names.size(); ++k) params[r.table.parameter_names[k]] = i.instance.params[k];
    e["params"] = params;
    e["ok"] = i.ok();
    e["error"] = i.error.empty() ? json(nullptr) : json(i.error);
    e["differences"] = i.differences;
    e["inspect"] = i.error.empty() ? toJson(i.summary) : json(nullptr);
    list.push_back(e);
  }
  j["instances"] = list;
  return j;
}

}  // namespace isoquad
