// The transport's reference mesh and curves in layout.json.
#include "transport/transport_json.h"

#include <nlohmann/json.hpp>

namespace isoquad {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

namespace {

// [kind, v0, v1, v2, w0, w1, w2]: the point as weights on up to three vertices.
nlohmann::json pointJson(const TriMesh& m, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return {0, p.index};
    case SurfacePoint::Kind::Edge: {
      const auto h = m.halfedge_handle(EdgeHandle(p.index), 0);
      return {1, m.from_vertex_handle(h).idx(), m.to_vertex_handle(h).idx(), p.t};
    }
    case SurfacePoint::Kind::Face: {
      const auto c = face_corners(m, FaceHandle(p.index));
      return {2, c[0].idx(), c[1].idx(), c[2].idx(), p.bary[0], p.bary[1], p.bary[2]};
    }
  }
  return {};
}

Result<SurfacePoint> pointFromJson(const TriMesh& m, const nlohmann::json& j) {
  using R = Result<SurfacePoint>;
  const int kind = j.at(0).get<int>();
  auto vertex = [&](size_t i) {
    const int v = j.at(i).get<int>();
    if (v < 0 || size_t(v) >= m.n_vertices()) throw std::out_of_range("vertex " + std::to_string(v) + " is not in the mesh");
    return VertexHandle(v);
  };
  if (kind == 0) return R::success(SurfacePoint::at_vertex(vertex(1)));
  if (kind == 1) {
    const auto h = m.find_halfedge(vertex(1), vertex(2));
    if (!h.is_valid()) return R::failure("an edge point names two vertices that share no edge");
    const EdgeHandle e = m.edge_handle(h);
    const double t = j.at(3).get<double>();
    return R::success(SurfacePoint::on_edge(e, m.halfedge_handle(e, 0) == h ? t : 1 - t));
  }
  if (kind == 2) {
    const VertexHandle a = vertex(1), b = vertex(2), c = vertex(3);
    for (FaceHandle f : m.vf_range(a)) {
      const auto fc = face_corners(m, f);
      std::array<double, 3> w{0, 0, 0};
      int found = 0;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i)
          if (fc[size_t(k)] == (i == 0 ? a : i == 1 ? b : c)) w[size_t(k)] = j.at(size_t(4 + i)).get<double>(), ++found;
      if (found == 3) return R::success(SurfacePoint::in_face(f, w));
    }
    return R::failure("a face point names three vertices of no face");
  }
  return R::failure("unknown surface point kind " + std::to_string(kind));
}

nlohmann::json curveJson(const TriMesh& m, const SurfaceCurve& c) {
  nlohmann::json pts = nlohmann::json::array();
  for (const SurfacePoint& p : c.points) pts.push_back(pointJson(m, p));
  return {{"closed", c.closed}, {"points", pts}};
}

Result<SurfaceCurve> curveFromJson(const TriMesh& m, const nlohmann::json& j) {
  SurfaceCurve c;
  c.closed = j.at("closed").get<bool>();
  for (const auto& p : j.at("points")) {
    auto q = pointFromJson(m, p);
    if (!q) return Result<SurfaceCurve>::failure(q.error);
    c.points.push_back(q.value);
  }
  return Result<SurfaceCurve>::success(std::move(c));
}

}  // namespace

nlohmann::json meshToJson(const TriMesh& mesh) {
  std::vector<double> points;
  std::vector<int> faces;
  for (VertexHandle v : mesh.vertices())
    for (int k = 0; k < 3; ++k) points.push_back(mesh.point(v)[k]);
  for (FaceHandle f : mesh.faces())
    for (VertexHandle v : face_corners(mesh, f)) faces.push_back(v.idx());
  return {{"points", points}, {"faces", faces}};
}

Result<TriMesh> meshFromJson(const nlohmann::json& j, const std::string& where) {
  using R = Result<TriMesh>;
  try {
    const auto points = j.at("points").get<std::vector<double>>();
    const auto faces = j.at("faces").get<std::vector<int>>();
    if (points.size() % 3 || faces.size() % 3) return R::failure(where + ": points and faces must come in threes");
    TriMesh m;
    for (size_t i = 0; i < points.size(); i += 3) m.add_vertex(TriMesh::Point(points[i], points[i + 1], points[i + 2]));
    for (size_t i = 0; i < faces.size(); i += 3) {
      for (size_t k = 0; k < 3; ++k)
        if (faces[i + k] < 0 || size_t(faces[i + k]) >= m.n_vertices()) return R::failure(where + ": face " + std::to_string(i / 3) + " names a vertex not in the mesh");
      if (!m.add_face(VertexHandle(faces[i]), VertexHandle(faces[i + 1]), VertexHandle(faces[i + 2])).is_valid())
        return R::failure(where + ": face " + std::to_string(i / 3) + " cannot be added (not manifold)");
    }
    return R::success(std::move(m));
  } catch (const std::exception& e) {
    return R::failure(where + ": " + e.what());
  }
}

nlohmann::json curvesToJson(const TriMesh& mesh, const LayoutCurves& curves) {
  nlohmann::json nodes = nlohmann::json::array(), arcs = nlohmann::json::array(), closed = nlohmann::json::array();
  for (const SurfacePoint& p : curves.nodes) nodes.push_back(pointJson(mesh, p));
  for (const CurveArc& a : curves.arcs)
    arcs.push_back({{"from", a.from}, {"to", a.to}, {"sharp", a.sharp}, {"curve", curveJson(mesh, a.curve)}});
  for (const SurfaceCurve& c : curves.closed_sharp) closed.push_back(curveJson(mesh, c));
  std::vector<int> sharp(curves.node_sharp.begin(), curves.node_sharp.end());
  return {{"nodes", nodes}, {"node_sharp", sharp}, {"arcs", arcs}, {"closed_sharp", closed}};
}

Result<LayoutCurves> curvesFromJson(const TriMesh& mesh, const nlohmann::json& j, const std::string& where) {
  using R = Result<LayoutCurves>;
  try {
    LayoutCurves c;
    for (const auto& p : j.at("nodes")) {
      auto q = pointFromJson(mesh, p);
      if (!q) return R::failure(where + ": node " + std::to_string(c.nodes.size()) + ": " + q.error);
      c.nodes.push_back(q.value);
    }
    for (int s : j.at("node_sharp").get<std::vector<int>>()) c.node_sharp.push_back(char(s != 0));
    if (c.node_sharp.size() != c.nodes.size()) return R::failure(where + ": node_sharp has another length than nodes");
    for (const auto& a : j.at("arcs")) {
      CurveArc arc;
      arc.from = a.at("from").get<int>(), arc.to = a.at("to").get<int>(), arc.sharp = a.at("sharp").get<bool>();
      if (arc.from < 0 || arc.to < 0 || size_t(arc.from) >= c.nodes.size() || size_t(arc.to) >= c.nodes.size())
        return R::failure(where + ": arc " + std::to_string(c.arcs.size()) + " names a node that does not exist");
      auto curve = curveFromJson(mesh, a.at("curve"));
      if (!curve) return R::failure(where + ": arc " + std::to_string(c.arcs.size()) + ": " + curve.error);
      arc.curve = std::move(curve.value);
      c.arcs.push_back(std::move(arc));
    }
    for (const auto& s : j.at("closed_sharp")) {
      auto curve = curveFromJson(mesh, s);
      if (!curve) return R::failure(where + ": closed sharp curve: " + curve.error);
      c.closed_sharp.push_back(std::move(curve.value));
    }
    return R::success(std::move(c));
  } catch (const std::exception& e) {
    return R::failure(where + ": " + e.what());
  }
}

}  // namespace isoquad
