#pragma once
// Test fixtures generated in code: small triangle meshes of known topology that every area's
// tests reuse. `n` is a resolution (cells along an edge / around a loop); all shapes stay at
// hundreds to a few thousand triangles for the resolutions tests use (n <= 16).
#include <array>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "mesh/polygon_soup.h"
#include "mesh/tri_mesh.h"

namespace isoquad::test {

// Closed axis-aligned cube [0,1]^3, n x n grid per side: chi=2, g=0, 12 sharp edges, 8 corners.
TriMesh makeCube(int n = 4);
// The 8 corner vertices of makeCube's mesh (coordinates all 0 or 1), in vertex order.
std::vector<int> cubeCorners(const TriMesh& cube);
// Closed torus (major radius 1, minor 0.35), nu x nv quads split in two: chi=0, g=1, smooth.
TriMesh makeTorus(int nu = 24, int nv = 12);
// Open "pair of pants": unit sphere (projected cube grid, 6 n^2 cells) with three holes
// (centred on +x, +y, +z): genus 0, 3 boundary loops, chi=-1, no sharp edges.
TriMesh makePants(int n = 8);
// `mesh` stretched and sheared (x * 1.1, y * 0.95, z + 0.05 x): the "other instance" of the
// pant replay tests, same connectivity, different geometry.
TriMesh stretched(TriMesh mesh);
// Slab [0,5]x[0,3]x[0,1] (scaled by 1/n per cell) with two square through-holes, sharp
// edges everywhere at the rims: closed, chi=-2, g=2.
TriMesh makeGenus2Plate(int n = 2);
// Closed surface of a union of unit voxels {i,j,k} (faces between voxels dropped), scaled
// by `cell`; sharp edges at every rim. For shapes of other genus (support/shapes_genus.h).
TriMesh makeVoxelSolid(const std::set<std::array<int, 3>>& voxels, double cell);
// Open cylinder (radius 1, height 2) with nu segments around and nv rows: chi=0, b=2.
TriMesh makeCylinder(int nu = 24, int nv = 8);
// Open tube of revolution round z, radius(t) at height `height` t (t in [0,1]), nu segments
// around and nv rows: chi=0, b=2; curved where radius(t) is (a neck: negative Gaussian curvature).
TriMesh makeTube(int nu, int nv, double height, const std::function<double(double)>& radius);
// Flat regular pentagon of circumradius 1 in z=0, centred at the origin (vertex 0, valence 5):
// ring k (1..rings) has 5k vertices on the pentagon scaled by k / rings, corners at every k-th;
// each boundary corner has two triangles. chi=1, b=1.
TriMesh makePentagon(int rings);
// Flat unit disk in z=0, `rings` rings of `nu` segments around a centre fan: chi=1, b=1.
TriMesh makeDisk(int nu = 24, int rings = 6);

// Writes `mesh` to `path`; the format follows the extension (.stl, .obj, .off, .ply, .glb,
// .gltf); `binary` picks binary STL/PLY/OFF. Returns false if the file could not be written.
bool writeMesh(const TriMesh& mesh, const std::string& path, bool binary = true);
// Writes `bytes` to `path` verbatim (for corrupted-file tests). Returns false on an I/O error.
bool writeBytes(const std::string& path, const std::string& bytes);
// Returns `mesh` as a polygon soup (its points and faces, same indices), as the readers give it.
PolygonSoup soupOf(const TriMesh& mesh);

}  // namespace isoquad::test
