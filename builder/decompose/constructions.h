#pragma once
// The registered constructions (region_layout.h), private to builder/decompose: one accessor
// each, defined in the file that holds the construction; region_layout.cpp is the registry.
#include "decompose/region_layout.h"

namespace isoquad {

const RegionLayout& fourCuboidPantLayout();   // cuboid/four_cuboid_pant.cpp
const RegionLayout& cutPantLayout();          // cuboid/four_cuboid_pant.cpp
const RegionLayout& hubRingPantLayout();      // cuboid/hub_ring_pant.cpp
const RegionLayout& cornerHubGridLayout();    // cuboid/corner_hub_pant.cpp
const RegionLayout& cornerHubCuboidLayout();  // cuboid/corner_hub_pant.cpp
const RegionLayout& sectorsLayout();          // cuboid/sectors_region.cpp
const RegionLayout& annulusArcsLayout();      // cuboid/annulus_region.cpp
const RegionLayout& faceSplitLayout();        // cuboid/face_split.cpp
const RegionLayout& pantsCutLayout();         // pants/pants_region.cpp
const RegionLayout& genusCutLayout();         // handles/genus_region.cpp
const RegionLayout& diskOGridLayout();        // direct/direct_regions.cpp
const RegionLayout& diskCornerPatchLayout();  // direct/direct_regions.cpp
const RegionLayout& torusLayoutConstruction();  // direct/direct_regions.cpp

}  // namespace isoquad
