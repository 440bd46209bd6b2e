// Checks on the soup as read: everything a half-edge mesh could not represent is found here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>

#include "mesh/checks.h"
#include "mesh/soup_repair.h"
#include "mesh/soup_topology.h"

namespace isoquad {
namespace {

std::string faceText(const PolygonSoup& soup, size_t f) {
  std::ostringstream o;
  o << "face " << f << " (";
  for (size_t i = 0; i < soup.faces[f].size(); ++i) o << (i ? ", v" : "v") << soup.faces[f][i];
  o << ")";
  return o.str();
}

std::string pointText(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
  return buf;
}

void add(CheckReport& r, const std::string& code, bool error, size_t count, std::string example,
         const std::string& what) {
  if (count) r.issues.push_back({code, error, count, std::move(example), std::to_string(count) + " " + what});
}

bool finite(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

}  // namespace

bool CheckReport::ok() const {
  return std::none_of(issues.begin(), issues.end(), [](const CheckIssue& i) { return i.error; });
}

bool CheckReport::buildable() const {
  for (const char* c : {"non_finite", "degenerate_faces", "duplicate_faces", "non_manifold_edges",
                        "non_manifold_vertices", "inconsistent_orientation", "non_orientable", "non_triangle"})
    if (const CheckIssue* i = find(c); i && i->error) return false;
  return true;
}

const CheckIssue* CheckReport::find(const std::string& code) const {
  for (const auto& i : issues)
    if (i.code == code) return &i;
  return nullptr;
}

CheckReport checkSoup(const PolygonSoup& soup, bool report_duplicate_vertices) {
  CheckReport r;
  // Non-finite coordinates.
  {
    size_t n = 0, first = 0;
    for (size_t i = 0; i < soup.points.size(); ++i)
      if (!finite(soup.points[i]) && n++ == 0) first = i;
    add(r, "non_finite", true, n, n ? "vertex " + std::to_string(first) + " at " + pointText(soup.points[first]) : "",
        "vertices with NaN or infinite coordinates");
  }
  // Faces repeating an index, and faces of (numerically) zero area.
  {
    Vec3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
    for (const auto& p : soup.points)
      if (finite(p)) lo.minimize(p), hi.maximize(p);
    const double diag2 = (hi - lo).sqrnorm();
    size_t nd = 0, fd = 0, nz = 0, fz = 0;
    for (size_t f = 0; f < soup.faces.size(); ++f) {
      const auto& fv = soup.faces[f];
      std::vector<int> s = fv;
      std::sort(s.begin(), s.end());
      if (std::adjacent_find(s.begin(), s.end()) != s.end()) {
        if (nd++ == 0) fd = f;
        continue;
      }
      Vec3 n(0, 0, 0);
      for (size_t i = 1; i + 1 < fv.size(); ++i)
        n += OpenMesh::cross(soup.points[fv[i]] - soup.points[fv[0]], soup.points[fv[i + 1]] - soup.points[fv[0]]);
      // Relative to the model size, so units do not matter.
      if (finite(n) && 0.5 * n.norm() <= 1e-14 * diag2 && nz++ == 0) fz = f;
    }
    add(r, "degenerate_faces", true, nd, nd ? faceText(soup, fd) + " repeats a vertex" : "",
        "faces that repeat a vertex");
    add(r, "zero_area", true, nz, nz ? faceText(soup, fz) + " at " + pointText(soup.points[soup.faces[fz][0]]) : "",
        "zero-area faces");
  }
  // Duplicate vertices (same position, different index).
  if (report_duplicate_vertices) {
    PolygonSoup copy{soup.points, {}, nullptr};
    size_t merged = mergeVertices(copy, 0.0);
    std::string example;
    if (merged) {
      std::map<std::array<double, 3>, size_t> seen;
      for (size_t i = 0; i < soup.points.size() && example.empty(); ++i) {
        if (!finite(soup.points[i])) continue;
        auto [it, fresh] = seen.emplace(std::array<double, 3>{soup.points[i][0] + 0.0, soup.points[i][1] + 0.0, soup.points[i][2] + 0.0}, i);
        if (!fresh) example = "v" + std::to_string(it->second) + " and v" + std::to_string(i) + " at " + pointText(soup.points[i]);
      }
    }
    add(r, "duplicate_vertices", true, merged, example, "duplicate vertices (same position, not shared by faces)");
  }
  // Duplicate faces; the edge checks below run on the faces without repeats.
  PolygonSoup uniq{soup.points, {}, nullptr};
  {
    std::map<std::vector<int>, size_t> seen;
    size_t nd = 0;
    std::string example;
    for (size_t f = 0; f < soup.faces.size(); ++f) {
      std::vector<int> key = soup.faces[f];
      std::sort(key.begin(), key.end());
      if (std::adjacent_find(key.begin(), key.end()) != key.end()) continue;
      auto [it, fresh] = seen.emplace(key, f);
      if (fresh) {
        uniq.faces.push_back(soup.faces[f]);
      } else if (nd++ == 0) {
        example = faceText(soup, f) + " repeats face " + std::to_string(it->second);
      }
    }
    add(r, "duplicate_faces", true, nd, example, "duplicate faces");
  }
  SoupEdges edges(uniq);
  // Non-manifold edges (more than two faces) and inconsistently oriented two-face edges.
  {
    size_t nm = 0, inc = 0;
    std::string nm_example, inc_example;
    std::pair<int, int> nm_first{-1, -1}, inc_first{-1, -1};
    edges.forEach([&](int a, int b, const std::vector<int>& fs) {
      if (fs.size() > 2) {
        ++nm;
        if (nm_first.first < 0 || std::make_pair(a, b) < nm_first) {
          nm_first = {a, b};
          std::ostringstream o;
          o << "edge (v" << a << ", v" << b << ") shared by " << fs.size() << " faces at " << pointText(uniq.points[a]);
          nm_example = o.str();
        }
      } else if (fs.size() == 2 && edges.direction(fs[0], a, b) == edges.direction(fs[1], a, b)) {
        ++inc;
        if (inc_first.first < 0 || std::make_pair(a, b) < inc_first) {
          inc_first = {a, b};
          std::ostringstream o;
          o << "edge (v" << a << ", v" << b << ") traversed the same way by two faces at " << pointText(uniq.points[a]);
          inc_example = o.str();
        }
      }
    });
    add(r, "non_manifold_edges", true, nm, nm_example, "non-manifold edges (more than two faces)");
    add(r, "inconsistent_orientation", true, inc, inc_example, "edges where neighbouring faces disagree on orientation");
  }
  // Non-manifold vertices: the faces around a vertex must form a single fan.
  {
    std::vector<std::vector<int>> vf(uniq.points.size());
    for (size_t f = 0; f < uniq.faces.size(); ++f)
      for (int v : uniq.faces[f]) vf[v].push_back(int(f));
    size_t nm = 0;
    std::string example;
    for (size_t v = 0; v < vf.size(); ++v) {
      const auto& fs = vf[v];
      if (fs.size() < 2) continue;
      std::vector<int> parent(fs.size());
      std::iota(parent.begin(), parent.end(), 0);
      auto root = [&](int i) { while (parent[i] != i) i = parent[i] = parent[parent[i]]; return i; };
      std::map<int, int> local;
      for (size_t i = 0; i < fs.size(); ++i) local[fs[i]] = int(i);
      for (size_t i = 0; i < fs.size(); ++i)
        for (int w : uniq.faces[fs[i]]) {
          if (w == int(v)) continue;
          for (int g : edges.faces(int(v), w)) {
            auto it = local.find(g);
            if (it != local.end()) parent[root(int(i))] = root(it->second);
          }
        }
      size_t fans = 0;
      for (size_t i = 0; i < fs.size(); ++i) fans += root(int(i)) == int(i);
      if (fans > 1 && nm++ == 0)
        example = "vertex " + std::to_string(v) + " at " + pointText(uniq.points[v]) + " joins " + std::to_string(fans) + " separate fans of faces";
    }
    add(r, "non_manifold_vertices", true, nm, example, "non-manifold vertices");
  }
  // Orientability: a consistent orientation must exist (it does not if some component is a
  // Moebius-like surface); only meaningful on manifold edges.
  {
    PolygonSoup copy = uniq;
    bool orientable = true;
    orientConsistently(copy, orientable);
    r.orientable = orientable;
    add(r, "non_orientable", true, orientable ? 0 : 1, "no consistent orientation exists",
        "non-orientable component(s)");
  }
  return r;
}

}  // namespace isoquad
