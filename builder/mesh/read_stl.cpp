// STL reader. Our own because OpenMesh's merges silently and does not report truncation.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mesh/mesh_error.h"
#include "mesh/read_formats.h"

namespace isoquad::detail {
namespace {

PolygonSoup readBinary(const std::string& path, size_t size) {
  std::ifstream in(path, std::ios::binary);
  char header[80];
  uint32_t count = 0;
  in.read(header, 80);
  in.read(reinterpret_cast<char*>(&count), 4);
  if (!in) throw MeshError(path, "truncated binary STL: no triangle count after the 80-byte header");
  const size_t expected = 84 + 50 * size_t(count);
  if (size < expected)
    throw MeshError(path, "truncated binary STL: header says " + std::to_string(count) +
                              " triangles (" + std::to_string(expected) + " bytes) but the file has " +
                              std::to_string(size) + " bytes (" +
                              std::to_string((size - 84) / 50) + " complete triangles)");
  PolygonSoup soup;
  soup.points.reserve(3 * size_t(count));
  soup.faces.reserve(count);
  char rec[50];
  for (uint32_t t = 0; t < count; ++t) {
    in.read(rec, 50);
    if (!in) throw MeshError(path, "read error in binary STL at triangle " + std::to_string(t));
    std::vector<int> face;
    for (int v = 0; v < 3; ++v) {
      float c[3];
      std::memcpy(c, rec + 12 + 12 * v, 12);
      face.push_back(int(soup.points.size()));
      soup.points.emplace_back(c[0], c[1], c[2]);
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

PolygonSoup readAscii(const std::string& path, size_t size) {
  std::ifstream in(path, std::ios::binary);
  // A file cut mid-line is truncated, whatever the broken last keyword looks like.
  char last = '\n';
  in.seekg(std::streamoff(size) - 1);
  in.get(last);
  in.seekg(0);
  PolygonSoup soup;
  std::string line, word;
  size_t line_no = 0, facets = 0;
  bool in_loop = false, ended = false;
  std::vector<int> face;
  auto fail = [&](const std::string& what) {
    if (last != '\n' && in.peek() == EOF)
      throw MeshError(path, "truncated ASCII STL: the file ends mid-line (line " + std::to_string(line_no) + ")");
    throw MeshError(path, "ASCII STL line " + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    if (!(ls >> word)) continue;
    if (word == "solid" || word == "facet" || word == "endfacet") {
      if (word == "facet") ++facets;
      if (word == "endfacet" && in_loop) fail("endfacet inside an open loop");
      continue;
    }
    if (word == "outer") {
      if (in_loop) fail("'outer loop' inside an open loop");
      in_loop = true;
      face.clear();
    } else if (word == "vertex") {
      if (!in_loop) fail("vertex outside 'outer loop'");
      std::string xs[3];
      double c[3];
      for (int a = 0; a < 3; ++a) {
        if (!(ls >> xs[a])) fail("vertex needs 3 coordinates");
        char* end = nullptr;
        c[a] = std::strtod(xs[a].c_str(), &end);
        if (*end != '\0') fail("'" + xs[a] + "' is not a number");
      }
      face.push_back(int(soup.points.size()));
      soup.points.emplace_back(c[0], c[1], c[2]);
    } else if (word == "endloop") {
      if (!in_loop) fail("endloop without 'outer loop'");
      if (face.size() < 3) fail("facet with " + std::to_string(face.size()) + " vertices");
      soup.faces.push_back(face);
      in_loop = false;
    } else if (word == "endsolid") {
      ended = true;
      if (in_loop) fail("endsolid inside an open loop");
    } else {
      fail("unexpected keyword '" + word + "'");
    }
  }
  if (in_loop) throw MeshError(path, "truncated ASCII STL: file ends inside a facet (line " +
                                         std::to_string(line_no) + ")");
  if (!ended) throw MeshError(path, "truncated ASCII STL: no 'endsolid' after " +
                                        std::to_string(facets) + " facets");
  return soup;
}

}  // namespace

PolygonSoup readStl(const std::string& path, std::string& format) {
  const size_t size = fileSize(path);
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, 84);
  const size_t got = size_t(in.gcount());
  // "solid" starts ASCII files, but some binary exporters also write it into the header, so
  // a size that matches the binary layout exactly wins.
  if (got == 84) {
    uint32_t count;
    std::memcpy(&count, head + 80, 4);
    if (84 + 50 * size_t(count) == size) {
      format = "stl-binary";
      return readBinary(path, size);
    }
  }
  if (got >= 5 && std::strncmp(head, "solid", 5) == 0) {
    format = "stl-ascii";
    return readAscii(path, size);
  }
  format = "stl-binary";
  if (got < 84)
    throw MeshError(path, "truncated binary STL: " + std::to_string(size) +
                              " bytes, shorter than the 84-byte header");
  return readBinary(path, size);
}

}  // namespace isoquad::detail
