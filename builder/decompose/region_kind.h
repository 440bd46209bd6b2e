#pragma once
// The topological class of a feature region, parsed once: what feature_regions.h computes
// from a region's Euler characteristic and loop count, and what layout.json records as a
// string ("disk", "annulus", "pant", "sphere", "loops-5", "genus-2-loops-3").
#include <string>

#include "util/result.h"

namespace isoquad {

enum class RegionClass { Sphere, Disk, Annulus, Pant, LoopsN, Genus, Count };

struct RegionKind {
  RegionClass cls = RegionClass::Sphere;
  int genus = 0;  // Genus: g >= 1; 0 for the others
  int loops = 0;  // boundary loops

  // Returns the class of a connected orientable region: chi = 2 - 2g - b.
  static RegionKind classify(long euler, size_t loops);
  // Returns the kind a name() string describes; error naming the string.
  static Result<RegionKind> parse(const std::string& name);
  // Returns the recorded name ("pant", "loops-4", "genus-1-loops-2").
  std::string name() const;

  bool is(RegionClass c) const { return cls == c; }
  bool operator==(const RegionKind& o) const { return cls == o.cls && genus == o.genus && loops == o.loops; }
  bool operator!=(const RegionKind& o) const { return !(*this == o); }
};

}  // namespace isoquad
