#include "family/family_check.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "family/build_family.h"
#include "mesh/mesh_error.h"
#include "mesh/read_mesh.h"
#include "mesh/soup_topology.h"
#include "util/input_error.h"

namespace isoquad {

bool FamilyReport::consistent() const {
  for (const auto& i : instances)
    if (!i.ok()) return false;
  return !instances.empty() && table_problems.empty();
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
  if (s.read.cad) {
    g.brep_faces = s.read.cad->faces;
    g.brep_edges = s.read.cad->edges;
    g.brep_vertices = s.read.cad->vertices;
    g.brep_feature_edges = s.brep_feature_edges;
  }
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
  cmp("B-Rep faces", long(ref.brep_faces), long(o.brep_faces));
  cmp("B-Rep edges", long(ref.brep_edges), long(o.brep_edges));
  cmp("B-Rep vertices", long(ref.brep_vertices), long(o.brep_vertices));
  cmp("B-Rep feature edges", long(ref.brep_feature_edges), long(o.brep_feature_edges));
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
  InputCheckOptions table_only;
  table_only.files = table_only.read_meshes = false;  // every mesh is inspected below
  r.table_problems = checkFamilyInputs(r.table, table_only, progress);
  FamilySignature ref;
  // Sharpness is decided for the family: every instance after the reference takes its
  // decisions on the curves whose dihedral is within the band (feature_decision.h).
  InspectOptions instance_options = options;
  const size_t n = r.table.instances.size();
  for (size_t i = 0; i < n; ++i) {
    InstanceReport ir;
    ir.instance = r.table.instances[i];
    progress.report("inspect", i + 1, n, ir.instance.mesh_cell);
    try {
      ir.summary = inspectMesh(ir.instance.mesh, instance_options);
    } catch (const MeshError& e) {
      ir.error = e.what();
    }
    if (ir.error.empty() && ir.summary.analysed) {
      FamilySignature sig = signatureOf(ir.summary);
      if (r.reference < 0) {
        r.reference = int(i);
        ref = sig;
        instance_options.features.reference = ir.summary.feature_reference;
      } else {
        ir.differences = signatureDifferences(ref, sig);
        if (!ir.differences.empty())  // name the curves, when the decision could
          for (const auto& d : ir.summary.features.differences) ir.differences.push_back(d);
        ir.summary.feature_reference.reset();  // only the reference's is needed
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
  j["parameter_units"] = r.table.parameter_units;
  j["reference"] = r.reference < 0 ? json(nullptr) : json(r.table.instances[r.reference].mesh_cell);
  j["consistent"] = r.consistent();
  j["table_problems"] = r.table_problems;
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

namespace {

std::string where(const FamilyInstance& in) { return "line " + std::to_string(in.row) + " (" + in.mesh_cell + ")"; }

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

void checkParameters(const FamilyTable& t, std::vector<std::string>& out) {
  const size_t n = t.instances.size(), d = t.parameter_names.size();
  for (size_t k = 0; k < d && n >= 2; ++k) {
    bool constant = true;
    for (const auto& in : t.instances) constant = constant && in.params[k] == t.instances[0].params[k];
    if (constant)
      out.push_back("column " + std::to_string(k + 2) + " (" + t.parameter_names[k] + "): every row has " +
                    number(t.instances[0].params[k]) + ": a constant parameter cannot be interpolated (drop the column)");
  }
  std::map<std::vector<double>, const FamilyInstance*> seen;
  for (const auto& in : t.instances) {
    auto [it, fresh] = seen.emplace(in.params, &in);
    if (fresh || d == 0) continue;
    std::string point;
    for (size_t k = 0; k < d; ++k) point += (k ? ", " : "") + t.parameter_names[k] + "=" + number(in.params[k]);
    out.push_back(where(in) + ": the same parameter point as " + where(*it->second) + " (" + point + ")");
  }
}

void checkNames(const FamilyTable& t, bool stems, std::vector<std::string>& out) {
  std::map<std::string, const FamilyInstance*> files, outputs;
  for (const auto& in : t.instances) {
    std::error_code ec;
    const std::string file = std::filesystem::weakly_canonical(in.mesh, ec).string();
    auto [f, fresh] = files.emplace(ec ? in.mesh : file, &in);
    if (!fresh) {
      out.push_back(where(in) + ": the same mesh file as " + where(*f->second));
      continue;
    }
    if (!stems) continue;
    const std::string obj = quadsPath("", in);  // the name the build writes it under
    auto [o, free] = outputs.emplace(obj, &in);
    if (!free) out.push_back(where(in) + ": writes " + obj + ", as does " + where(*o->second) + " (rename one of the files)");
  }
}

// What the first pass learns of one mesh (or why it could not).
struct MeshHeader {
  std::string error;
  SoupTopology topology;
  std::optional<cad::CadSummary> cad;  // CAD input
};

MeshHeader readHeader(const FamilyInstance& in, bool read, const ReadOptions& options) {
  MeshHeader h;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(in.mesh, ec)) {
    h.error = std::filesystem::exists(in.mesh, ec) ? in.mesh + ": not a regular file" : in.mesh + ": no such file";
    return h;
  }
  if (!read) {
    if (!std::ifstream(in.mesh)) h.error = in.mesh + ": cannot open the file (unreadable)";
    return h;
  }
  try {
    ReadReport report;
    h.topology = soupTopology(readMesh(in.mesh, options, report));
    h.cad = report.cad;
  } catch (const std::exception& e) {
    h.error = e.what();
  }
  return h;
}

void compareTopology(const FamilyInstance& in, const MeshHeader& h, const FamilyInstance* ref, const MeshHeader* rh,
                     std::vector<std::string>& out) {
  const SoupTopology& t = h.topology;
  const SoupTopology* r = rh ? &rh->topology : nullptr;
  if (t.faces == 0) return out.push_back(where(in) + ": no faces");
  if (t.invalid_faces)
    out.push_back(where(in) + ": " + std::to_string(t.invalid_faces) + " faces use vertex indices outside the file's vertices");
  if (t.nonmanifold_edges)
    out.push_back(where(in) + ": " + std::to_string(t.nonmanifold_edges) + " non-manifold edges (shared by 3+ faces)");
  if (!r) return;
  auto cmp = [&](const char* what, long a, long b) {
    if (a != b)
      out.push_back(where(in) + ": " + what + " " + std::to_string(b) + ", " + where(*ref) + " has " + std::to_string(a));
  };
  cmp("components", r->components, t.components);
  cmp("euler characteristic", r->euler, t.euler);
  cmp("boundary loops", long(r->boundary_loops), long(t.boundary_loops));
  // Family consistency by the B-Rep: the same faces, edges and vertices, in the same unit.
  if (bool(h.cad) != bool(rh->cad))
    return out.push_back(where(in) + ": " + (h.cad ? "a CAD file" : "a mesh file") + ", " + where(*ref) + " is " +
                         (rh->cad ? "a CAD file" : "a mesh file"));
  if (!h.cad) return;
  cmp("B-Rep faces", long(rh->cad->faces), long(h.cad->faces));
  cmp("B-Rep edges", long(rh->cad->edges), long(h.cad->edges));
  cmp("B-Rep vertices", long(rh->cad->vertices), long(h.cad->vertices));
  if (h.cad->unit != rh->cad->unit)
    out.push_back(where(in) + ": length unit '" + h.cad->unit + "', " + where(*ref) + " has '" + rh->cad->unit +
                  "' (give --unit to convert every file to one unit)");
}

}  // namespace

std::vector<std::string> checkFamilyInputs(const FamilyTable& t, const InputCheckOptions& options, Progress& progress) {
  std::vector<std::string> out;
  if (options.parameters) checkParameters(t, out);
  checkNames(t, options.output_stems, out);
  const size_t n = t.instances.size();
  if (!options.files) return out;
  std::vector<MeshHeader> headers(n);
  std::atomic<size_t> next{0}, finished{0};
  auto work = [&] {
    for (size_t i; (i = next++) < n;) {
      headers[i] = readHeader(t.instances[i], options.read_meshes, options.read);
      if (options.read_meshes) progress.report("check", ++finished, n, t.instances[i].mesh_cell);
    }
  };
  const size_t threads = std::min<size_t>(size_t(std::max(1, options.threads)), n);
  std::vector<std::thread> pool;
  for (size_t k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (options.read_meshes) {
    size_t lo = SIZE_MAX, hi = 0, read = 0;
    for (const auto& h : headers)
      if (h.error.empty()) ++read, lo = std::min(lo, h.topology.faces), hi = std::max(hi, h.topology.faces);
    progress.done("check", std::to_string(read) + " of " + std::to_string(n) + " meshes read" +
                               (read ? ", " + std::to_string(lo) + "-" + std::to_string(hi) + " faces" : ""));
  }
  const FamilyInstance* ref = nullptr;
  const MeshHeader* ref_header = nullptr;
  for (size_t i = 0; i < n; ++i) {
    const FamilyInstance& in = t.instances[i];
    if (!headers[i].error.empty()) {
      out.push_back(where(in) + ": " + headers[i].error);
      continue;
    }
    if (!options.read_meshes) continue;
    compareTopology(in, headers[i], ref, ref_header, out);
    if (!ref && headers[i].topology.faces) ref = &in, ref_header = &headers[i];
  }
  return out;
}

void requireFamilyInputs(const FamilyTable& t, const InputCheckOptions& options, Progress& progress) {
  throwInputProblems(t.csv_path, checkFamilyInputs(t, options, progress));
}

void throwInputProblems(const std::string& csv, const std::vector<std::string>& problems) {
  if (problems.empty()) return;
  std::string text = std::to_string(problems.size()) + (problems.size() == 1 ? " problem" : " problems") +
                     " found in the first pass (nothing was meshed or fitted):";
  for (const auto& p : problems) text += "\n  " + p;
  throw InputError(csv, text);
}

}  // namespace isoquad
