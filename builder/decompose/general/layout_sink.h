#pragma once
// Internal to the general construction: the layout curves being built. Nodes at input
// vertices are made once per vertex; an arc's ends are made exactly its nodes' points.
#include <map>

#include "decompose/decompose.h"

namespace isoquad::general {

class LayoutSink {
 public:
  explicit LayoutSink(const TriMesh& mesh) : mesh_(mesh) {}
  // Returns the node at input vertex v, made on first use.
  int vertexNode(int v, bool sharp);
  // Returns the node at input vertex v, or -1 when there is none.
  int nodeAt(int v) const;
  // Returns a new node at p.
  int addNode(const SurfacePoint& p, bool sharp);
  // Adds the arc c from node `from` to node `to` (its end points replaced by the nodes').
  void addArc(SurfaceCurve c, int from, int to, bool sharp);
  const SurfacePoint& node(int n) const { return out_.nodes[size_t(n)]; }
  LayoutCurves& curves() { return out_; }

 private:
  const TriMesh& mesh_;
  std::map<int, int> vertex_node_;
  LayoutCurves out_;
};

}  // namespace isoquad::general
