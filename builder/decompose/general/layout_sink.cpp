#include "decompose/general/layout_sink.h"

namespace isoquad::general {

int LayoutSink::vertexNode(int v, bool sharp) {
  if (int n = nodeAt(v); n >= 0) return n;
  const int n = addNode(SurfacePoint::at_vertex(OpenMesh::VertexHandle(v)), sharp);
  vertex_node_[v] = n;
  return n;
}

int LayoutSink::nodeAt(int v) const {
  auto it = vertex_node_.find(v);
  return it == vertex_node_.end() ? -1 : it->second;
}

int LayoutSink::addNode(const SurfacePoint& p, bool sharp) {
  out_.nodes.push_back(canonical(mesh_, p, 1e-7));
  out_.node_sharp.push_back(sharp);
  return int(out_.nodes.size()) - 1;
}

void LayoutSink::addArc(SurfaceCurve c, int from, int to, bool sharp) {
  // Points a hair from a vertex or an edge (a segment pulled back through a chart crossing an
  // edge right beside its end) are put on it, and repeated points dropped: a segment of zero
  // length has no image in a chart (the transport's).
  std::vector<SurfacePoint> clean;
  for (const SurfacePoint& q : c.points) {
    SurfacePoint r = canonical(mesh_, q, 1e-7);
    if (clean.empty() || !same_point(mesh_, clean.back(), r, 1e-9)) clean.push_back(r);
  }
  c.points = std::move(clean);
  auto& p = c.points;
  // An end computed through a chart lands within rounding of its node: it is replaced when the
  // node shares a face with the next point, else the node is put in front of it.
  auto attach = [&](const SurfacePoint& node, bool front) {
    if (p.empty()) {
      p.push_back(node);
      return;
    }
    SurfacePoint& end = front ? p.front() : p.back();
    const SurfacePoint& next = p.size() > 1 ? (front ? p[1] : p[p.size() - 2]) : node;
    if (same_point(mesh_, node, end, 1e-9) || (p.size() > 1 && common_face(mesh_, node, next).is_valid()))
      end = node;
    else if (front)
      p.insert(p.begin(), node);
    else
      p.push_back(node);
  };
  attach(out_.nodes[size_t(from)], true);
  attach(out_.nodes[size_t(to)], false);
  if (p.size() < 2) p = {out_.nodes[size_t(from)], out_.nodes[size_t(to)]};
  out_.arcs.push_back({std::move(c), from, to, sharp});
}

}  // namespace isoquad::general
