// ASCII OFF reader. Our own, not OpenMesh's: OpenMesh's OFF parser trusts the per-face
// vertex count, and a corrupted count made it allocate gigabytes (found by tests/mesh fuzz).
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "mesh/mesh_error.h"
#include "mesh/read_formats.h"

namespace isoquad::detail {
namespace {

// Returns the next non-empty, non-comment line (without the comment); false at the end.
bool nextLine(std::istream& in, std::string& line, size_t& line_no) {
  while (std::getline(in, line)) {
    ++line_no;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

bool parseLong(const std::string& s, long& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && *end == '\0' && errno == 0;
}

}  // namespace

PolygonSoup readOff(const std::string& path) {
  const size_t size = fileSize(path);
  std::ifstream in(path, std::ios::binary);
  std::string line, tok;
  size_t line_no = 0;
  auto fail = [&](const std::string& what) {
    throw MeshError(path, "OFF line " + std::to_string(line_no) + ": " + what);
  };
  if (!nextLine(in, line, line_no)) throw MeshError(path, "empty OFF file");
  std::istringstream head(line);
  head >> tok;
  // Optional vertex-attribute prefixes (ST, C, N, 4, n) before "OFF"; only 3D is supported.
  if (tok.size() < 3 || tok.compare(tok.size() - 3, 3, "OFF") != 0)
    fail("not an OFF file (first word '" + tok + "', expected OFF)");
  if (tok.find('4') != std::string::npos || (tok.find('n') != std::string::npos))
    fail("only 3D OFF is supported ('" + tok + "')");
  std::string rest;
  if (head >> rest && rest == "BINARY") fail("binary OFF is not supported (use ASCII OFF or PLY)");
  std::istringstream counts(rest.empty() ? "" : line.substr(line.find(rest)));
  if (rest.empty()) {
    if (!nextLine(in, line, line_no)) fail("missing the vertex/face counts");
    counts = std::istringstream(line);
  }
  std::string sv, sf;
  long nv = -1, nf = -1;
  if (!(counts >> sv >> sf) || !parseLong(sv, nv) || !parseLong(sf, nf) || nv < 0 || nf < 0)
    fail("bad counts line (expected: vertices faces edges)");
  // Each vertex and face needs at least a few bytes: refuse impossible counts up front.
  if (size_t(nv) + size_t(nf) > size)
    fail("header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
         " faces but the file has only " + std::to_string(size) + " bytes (truncated or corrupt)");
  PolygonSoup soup;
  soup.points.reserve(size_t(nv));
  for (long i = 0; i < nv; ++i) {
    if (!nextLine(in, line, line_no))
      throw MeshError(path, "truncated OFF: " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    std::istringstream ls(line);
    double c[3];
    for (double& x : c) {
      if (!(ls >> tok)) fail("vertex " + std::to_string(i) + " needs 3 coordinates");
      char* end = nullptr;
      x = std::strtod(tok.c_str(), &end);
      if (*end != '\0') fail("'" + tok + "' is not a number");
    }
    soup.points.emplace_back(c[0], c[1], c[2]);
  }
  soup.faces.reserve(size_t(nf));
  for (long f = 0; f < nf; ++f) {
    if (!nextLine(in, line, line_no))
      throw MeshError(path, "truncated OFF: " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    std::istringstream ls(line);
    long n = 0;
    if (!(ls >> tok) || !parseLong(tok, n) || n < 3 || size_t(n) > line.size())
      fail("face " + std::to_string(f) + ": bad vertex count '" + tok + "'");
    std::vector<int> face;
    for (long k = 0; k < n; ++k) {
      long v = -1;
      if (!(ls >> tok) || !parseLong(tok, v)) fail("face " + std::to_string(f) + " needs " + std::to_string(n) + " vertex indices");
      if (v < 0 || v >= nv)
        fail("face " + std::to_string(f) + " uses vertex " + std::to_string(v) + ", the file has " + std::to_string(nv));
      face.push_back(int(v));
    }
    soup.faces.push_back(std::move(face));  // any colour values after the indices are ignored
  }
  return soup;
}

}  // namespace isoquad::detail
