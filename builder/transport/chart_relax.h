#pragma once
// Internal to the transport: the instance's disk map improved so that the map instance ->
// reference is as rigid as possible (ARAP, Liu et al. 2008, local/global), its boundary kept:
// per instance triangle the closest rotation to the composite Jacobian (instance triangle ->
// its image on the reference surface, through the reference's disk map), then one sparse
// Cholesky solve for the interior uv. The MVC map is the start.
//
// The strain is measured in the least-squares sense (plain ARAP) or, as an option, in an L1 norm
// (iteratively reweighted: each triangle's weight 1 / its strain): a least-squares energy
// spreads a change that happens in one place (an arm that shortens) over the whole region, so
// vertices slide where the shape did not change; the L1 minimiser keeps the strain where it
// must be and leaves the rest rigid (a tee's junction while an arm shortens: 6.0 -> 2.0 edge
// lengths of drift), but it also concentrates the strain of two triangulations' differences into
// narrow bands, which bend traced arcs (worst quads 0.40 -> 0.02 on a filleted tee; figures in
// docs/layout.md). A step that would flip a triangle is not taken (L1: it is first halved, at
// most 6 times, and also refused when it collapses one): a step rejection standing in for the
// issue's injectivity barrier.
#include <string>

#include "transport/region_chart.h"

namespace isoquad::transport {

struct RelaxReport {
  int iterations = 0;        // iterations taken
  bool stopped_by_flip = false;
};

struct RelaxOptions {
  int iterations = 8;  // local/global steps
  // The strain's norm: 2 (least squares, plain ARAP, the default) or 1 (L1; give it 40 steps,
  // the reweighting settles in about 20).
  double norm = 2;
  // Strains below this (relative to the triangle's size) weigh as this one: the L1 weights' floor,
  // a strain of 1 %, the order of what two triangulations of one surface differ by (a map
  // between them is piecewise linear over both: its strain there is noise, not shape).
  double strain_floor = 1e-2;
  // L1 only: a step may not squash a triangle below this shape (det / squared Frobenius norm of
  // the composite Jacobian: 1/2 for a similarity; 0.01 = a 100:1 stretch), unless it already
  // was: the weights would otherwise let a triangle in the strained part collapse. (Applied to
  // the least-squares steps too, a floor of 0.1 held them back: on affinely changed parts the
  // drift against the exact map doubled.) Least-squares steps are only kept from flipping.
  double worst_shape = 0.01;
};

// The relaxation for a strain norm (knownMapStrain, transport.h): "l2" (plain ARAP, 8 steps) or
// "l1" (40 steps).
RelaxOptions relaxOptionsFor(const std::string& strain);

// Improves inst's interior uv against `ref` (the paired reference chart) and rebuilds its
// locator; error when the solve fails.
Result<RelaxReport> relaxChart(const RegionChart& ref, RegionChart& inst, const RelaxOptions& options = {});

}  // namespace isoquad::transport
