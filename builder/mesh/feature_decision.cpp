#include "mesh/feature_decision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

namespace isoquad {
namespace {

constexpr size_t kSamples = 16;  // points per curve for matching: enough to tell parallel rows apart

std::vector<int> curveEdges(const TriMesh& mesh, const FeatureCurve& c) {
  std::vector<int> out;
  const size_t n = c.vertices.size(), edges = c.closed ? n : n - 1;
  for (size_t i = 0; i < edges; ++i) {
    auto h = mesh.find_halfedge(TriMesh::VertexHandle(c.vertices[i]), TriMesh::VertexHandle(c.vertices[(i + 1) % n]));
    if (h.is_valid()) out.push_back(mesh.edge_handle(h).idx());
  }
  return out;
}

double meanDihedral(const TriMesh& mesh, const std::vector<int>& edges, const std::vector<double>& dihedral) {
  double sum = 0, len = 0;
  for (int e : edges) {
    const double l = mesh.calc_edge_length(TriMesh::EdgeHandle(e));
    sum += l * dihedral[size_t(e)], len += l;
  }
  return len > 0 ? sum / len : 0.0;
}

std::vector<Vec3> samplesOf(const TriMesh& mesh, const FeatureCurve& c) {
  std::vector<Vec3> p;
  for (int v : c.vertices) p.push_back(mesh.point(TriMesh::VertexHandle(v)));
  if (c.closed) p.push_back(p.front());
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  const double total = s.back();
  std::vector<Vec3> out;
  const size_t steps = c.closed ? kSamples : kSamples - 1;
  size_t k = 0;
  for (size_t j = 0; j < kSamples; ++j) {
    const double at = total * double(j) / double(steps);
    while (k + 2 < p.size() && s[k + 1] < at) ++k;
    const double seg = s[k + 1] - s[k], t = seg > 0 ? std::clamp((at - s[k]) / seg, 0.0, 1.0) : 0.0;
    out.push_back(p[k] + t * (p[k + 1] - p[k]));
  }
  return out;
}

double pointSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.sqrnorm(), t = l2 > 0 ? std::clamp(OpenMesh::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double pointPolyline(const Vec3& p, const std::vector<Vec3>& q, bool closed) {
  double best = std::numeric_limits<double>::infinity();
  if (q.size() == 1) return (p - q[0]).norm();
  const size_t segs = closed ? q.size() : q.size() - 1;
  for (size_t i = 0; i < segs; ++i) best = std::min(best, pointSegment(p, q[i], q[(i + 1) % q.size()]));
  return best;
}

struct Polyline {
  const std::vector<Vec3>* points;
  bool closed;
};

// Mean over a's samples of the distance to the nearest of `set`.
double meanDistance(const std::vector<Vec3>& a, const std::vector<Polyline>& set) {
  if (set.empty()) return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (const Vec3& p : a) {
    double best = std::numeric_limits<double>::infinity();
    for (const Polyline& q : set) best = std::min(best, pointPolyline(p, *q.points, q.closed));
    sum += best;
  }
  return sum / double(a.size());
}

std::string point(const Vec3& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.4g, %.4g, %.4g)", p[0], p[1], p[2]);
  return b;
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// "the open sharp curve from (..) to (..), 12.3 long, dihedral 41.2 deg"
std::string describe(const std::vector<Vec3>& samples, bool closed, double length, double dihedral, double diagonal) {
  std::string where = closed ? "closed curve through " + point(samples.front()) + " and " + point(samples[samples.size() / 2])
                             : "open curve from " + point(samples.front()) + " to " + point(samples.back());
  return where + ", " + number(length) + " long (" + number(100 * length / std::max(diagonal, 1e-300)) +
         " % of the diagonal), mean dihedral " + number(dihedral) + " deg";
}

// The bounding box of the mesh's vertices.
std::pair<Vec3, Vec3> boundingBox(const TriMesh& mesh) {
  Vec3 lo(0, 0, 0), hi(0, 0, 0);
  if (mesh.n_vertices()) lo = hi = mesh.point(*mesh.vertices_begin());
  for (auto v : mesh.vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
  return {lo, hi};
}

// The map, axis by axis affine, taking box (lo, hi) onto the reference's; an axis along which
// either box is flat keeps its scale.
struct BoxMap {
  Vec3 lo, ref_lo, scale{1, 1, 1};
  Vec3 operator()(const Vec3& p) const {
    Vec3 q;
    for (int k = 0; k < 3; ++k) q[k] = ref_lo[k] + (p[k] - lo[k]) * scale[k];
    return q;
  }
};

BoxMap boxMap(const std::pair<Vec3, Vec3>& box, const FeatureReference& ref) {
  BoxMap m;
  m.lo = box.first;
  m.ref_lo = ref.box_min;
  const double flat = 1e-9 * std::max(ref.diagonal, 1e-300);
  for (int k = 0; k < 3; ++k) {
    const double a = box.second[k] - box.first[k], b = ref.box_max[k] - ref.box_min[k];
    m.scale[k] = a > flat && b > flat ? b / a : 1.0;
  }
  return m;
}

struct Candidate {
  FeatureCurve curve;
  std::vector<int> edges;
  std::vector<Vec3> samples;
  std::vector<Vec3> image;  // the samples in the reference's frame (BoxMap)
  double dihedral = 0;
};

}  // namespace

FeatureDecision decideFeatures(const TriMesh& mesh, const FeatureOptions& o) {
  FeatureDecision d;
  const std::vector<double> dihedral = edgeDihedrals(mesh);
  // The band stays inside (0, 180) deg: at most half the way to either end.
  const double band = std::min({o.sharp_band_deg, 0.5 * o.sharp_angle_deg, 0.5 * (180 - o.sharp_angle_deg)});
  const double lo = o.sharp_angle_deg - band, hi = o.sharp_angle_deg + band;
  const auto box = boundingBox(mesh);
  const double diagonal = (box.second - box.first).norm();
  const FeatureReference* ref = o.reference.get();
  d.own.box_min = box.first, d.own.box_max = box.second, d.own.diagonal = diagonal;
  BoxMap to_ref;
  if (ref) to_ref = boxMap(box, *ref);
  auto image = [&](std::vector<Vec3> pts) {
    for (Vec3& p : pts) p = to_ref(p);
    return pts;
  };

  // 1. Candidate curves.
  std::vector<char> candidate(mesh.n_edges(), 0);
  for (auto e : mesh.edges()) candidate[size_t(e.idx())] = !mesh.is_boundary(e) && dihedral[size_t(e.idx())] > lo;
  std::vector<Candidate> cands;
  for (FeatureCurve& c : featureGraphOfEdges(mesh, candidate, o.corner_turn_deg).curves) {
    if (c.boundary) continue;
    Candidate k;
    k.edges = curveEdges(mesh, c);
    k.dihedral = meanDihedral(mesh, k.edges, dihedral);
    k.samples = samplesOf(mesh, c);
    if (ref) k.image = image(k.samples);
    k.curve = std::move(c);
    cands.push_back(std::move(k));
  }

  // 2. Per-curve decision.
  std::vector<Polyline> ref_lines;
  if (ref)
    for (const ReferenceCurve& r : ref->curves) ref_lines.push_back({&r.samples, r.closed});
  d.feature_edge.assign(mesh.n_edges(), 0);
  std::vector<std::string> notes, dangling;
  for (const Candidate& k : cands) {
    bool sharp = k.dihedral > o.sharp_angle_deg;
    if (ref && k.dihedral <= hi) {
      // The nearest reference candidate by the symmetric mean distance of the polylines.
      double best = std::numeric_limits<double>::infinity();
      int bi = -1;
      for (size_t r = 0; r < ref->curves.size(); ++r) {
        const double dist = 0.5 * (meanDistance(k.image, {ref_lines[r]}) +
                                   meanDistance(ref->curves[r].samples, {{&k.image, k.curve.closed}}));
        if (dist < best) best = dist, bi = int(r);
      }
      const bool matched = bi >= 0 && best <= o.match_distance * ref->diagonal;
      const bool family = matched && ref->curves[size_t(bi)].sharp;
      if (family != sharp)
        notes.push_back(
            std::string(family ? "kept" : "dropped") + " the " +
            describe(k.samples, k.curve.closed, k.curve.length, k.dihedral, diagonal) + " (within the band " + number(lo) +
            "-" + number(hi) + " deg): " +
            (matched ? std::string("its reference curve (mean dihedral ") + number(ref->curves[size_t(bi)].dihedral_deg) +
                           " deg) is " + (family ? "sharp" : "not sharp")
                     : "no reference curve lies within " + number(o.match_distance * 100) + " % of the diagonal of it"));
      sharp = family;
    }
    if (sharp)
      for (int e : k.edges) d.feature_edge[size_t(e)] = 1;
    ReferenceCurve rc;
    rc.samples = k.samples;
    rc.closed = k.curve.closed;
    rc.sharp = sharp;
    rc.length = k.curve.length;
    rc.dihedral_deg = k.dihedral;
    d.own.curves.push_back(std::move(rc));
  }

  // 3. Weak open curves ending inside a face are dropped, until none is left.
  for (bool changed = true; changed;) {
    changed = false;
    d.graph = featureGraphOfEdges(mesh, d.feature_edge, o.corner_turn_deg);
    std::vector<int> degree(mesh.n_vertices(), 0);
    for (auto e : mesh.edges())
      if (mesh.is_boundary(e) || d.feature_edge[size_t(e.idx())])
        for (int s = 0; s < 2; ++s) ++degree[size_t(mesh.to_vertex_handle(mesh.halfedge_handle(e, s)).idx())];
    dangling.clear();
    for (const FeatureCurve& c : d.graph.curves) {
      if (c.boundary || c.closed) continue;
      if (degree[size_t(c.vertices.front())] != 1 && degree[size_t(c.vertices.back())] != 1) continue;
      const std::vector<int> edges = curveEdges(mesh, c);
      const double mean = meanDihedral(mesh, edges, dihedral);
      const std::string what = describe(samplesOf(mesh, c), false, c.length, mean, diagonal);
      if (mean > hi && c.length >= o.dangling_min_length * diagonal) {
        dangling.push_back("an open sharp curve ends inside a face: the " + what +
                                   " is too strong to drop (it would be with a mean dihedral <= " + number(hi) +
                                   " deg or a length < " + number(100 * o.dangling_min_length) + " % of the diagonal)");
        continue;
      }
      for (int e : edges) d.feature_edge[size_t(e)] = 0;
      notes.push_back("dropped the " + what + ": it ends inside a face and is weak (mean dihedral <= " + number(hi) +
                              " deg or length < " + number(100 * o.dangling_min_length) + " % of the diagonal)");
      changed = true;
    }
  }
  d.graph.notes = std::move(notes);
  d.graph.dangling = std::move(dangling);
  for (size_t i = 0; i < cands.size(); ++i) {
    bool kept = false;
    for (int e : cands[i].edges) kept = kept || d.feature_edge[size_t(e)];
    d.own.curves[i].kept = kept;
  }
  const FeatureGraph& g = d.graph;
  d.own.feature_curves = g.curves.size();
  d.own.corners = g.corners.size();
  for (const FeatureCurve& c : g.curves) d.own.closed_curves += c.closed;

  // 4. Against the reference: name what differs when the graph's counts do.
  if (ref && (ref->feature_curves != d.own.feature_curves || ref->closed_curves != d.own.closed_curves ||
              ref->corners != d.own.corners)) {
    std::vector<std::vector<Vec3>> mine_pts;
    std::vector<char> mine_closed;
    for (const FeatureCurve& c : g.curves)
      if (!c.boundary) mine_pts.push_back(image(samplesOf(mesh, c))), mine_closed.push_back(c.closed);
    std::vector<Polyline> mine, theirs;
    for (size_t i = 0; i < mine_pts.size(); ++i) mine.push_back({&mine_pts[i], mine_closed[i] != 0});
    for (const ReferenceCurve& r : ref->curves)
      if (r.kept) theirs.push_back({&r.samples, r.closed});
    const double radius = o.match_distance * ref->diagonal;
    for (const ReferenceCurve& r : ref->curves)
      if (r.kept && meanDistance(r.samples, mine) > radius)
        d.graph.differences.push_back("the reference's sharp " + describe(r.samples, r.closed, r.length, r.dihedral_deg, ref->diagonal) +
                                      " has no sharp curve of this instance within " + number(100 * o.match_distance) +
                                      " % of the diagonal");
    for (size_t i = 0, j = 0; i < g.curves.size(); ++i) {
      const FeatureCurve& c = g.curves[i];
      if (c.boundary) continue;
      const std::vector<Vec3>& s = mine_pts[j++];
      if (meanDistance(s, theirs) > radius)
        d.graph.differences.push_back("this instance's sharp " +
                                      describe(samplesOf(mesh, c), c.closed, c.length, meanDihedral(mesh, curveEdges(mesh, c), dihedral), diagonal) +
                                      " has no sharp curve of the reference within " + number(100 * o.match_distance) +
                                      " % of the diagonal");
    }
  }
  return d;
}

std::shared_ptr<const FeatureReference> featureReference(const TriMesh& mesh, FeatureOptions options) {
  options.reference = nullptr;
  return std::make_shared<const FeatureReference>(decideFeatures(mesh, options).own);
}

nlohmann::json featureReferenceToJson(const FeatureReference& r) {
  nlohmann::json curves = nlohmann::json::array();
  for (const ReferenceCurve& c : r.curves) {
    nlohmann::json pts = nlohmann::json::array();
    for (const Vec3& p : c.samples) pts.push_back({p[0], p[1], p[2]});
    curves.push_back({{"closed", c.closed}, {"sharp", c.sharp}, {"kept", c.kept}, {"length", c.length},
                      {"dihedral_deg", c.dihedral_deg}, {"samples", pts}});
  }
  return {{"version", 1},          {"box_min", {r.box_min[0], r.box_min[1], r.box_min[2]}},
          {"box_max", {r.box_max[0], r.box_max[1], r.box_max[2]}}, {"diagonal", r.diagonal},   {"feature_curves", r.feature_curves},
          {"closed_curves", r.closed_curves}, {"corners", r.corners}, {"curves", curves}};
}

bool featureReferenceFromJson(const nlohmann::json& j, FeatureReference& r, std::string& error) {
  try {
    if (j.at("version").get<int>() != 1) {
      error = "version " + j.at("version").dump() + " (this build reads 1)";
      return false;
    }
    r = FeatureReference{};
    for (int k = 0; k < 3; ++k)
      r.box_min[k] = j.at("box_min").at(size_t(k)).get<double>(), r.box_max[k] = j.at("box_max").at(size_t(k)).get<double>();
    r.diagonal = j.at("diagonal").get<double>();
    r.feature_curves = j.at("feature_curves").get<size_t>();
    r.closed_curves = j.at("closed_curves").get<size_t>();
    r.corners = j.at("corners").get<size_t>();
    for (const auto& c : j.at("curves")) {
      ReferenceCurve rc;
      rc.closed = c.at("closed").get<bool>();
      rc.sharp = c.at("sharp").get<bool>();
      rc.kept = c.at("kept").get<bool>();
      rc.length = c.at("length").get<double>();
      rc.dihedral_deg = c.at("dihedral_deg").get<double>();
      for (const auto& p : c.at("samples")) rc.samples.emplace_back(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
      if (rc.samples.empty()) {
        error = "a curve without samples";
        return false;
      }
      r.curves.push_back(std::move(rc));
    }
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  return true;
}

}  // namespace isoquad
