#include "mesh/soup_topology.h"

#include <algorithm>

namespace isoquad {

uint64_t SoupEdges::key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

SoupEdges::SoupEdges(const PolygonSoup& soup) : soup_(soup) {
  map_.reserve(soup.faces.size() * 2);
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& fv = soup.faces[f];
    for (size_t i = 0; i < fv.size(); ++i) {
      auto& list = map_[key(fv[i], fv[(i + 1) % fv.size()])];
      if (list.empty() || list.back() != int(f)) list.push_back(int(f));
    }
  }
}

const std::vector<int>& SoupEdges::faces(int a, int b) const {
  auto it = map_.find(key(a, b));
  return it == map_.end() ? empty_ : it->second;
}

int SoupEdges::direction(int f, int a, int b) const {
  const auto& fv = soup_.faces[f];
  for (size_t i = 0; i < fv.size(); ++i) {
    int u = fv[i], w = fv[(i + 1) % fv.size()];
    if (u == a && w == b) return 1;
    if (u == b && w == a) return -1;
  }
  return 0;
}

}  // namespace isoquad
