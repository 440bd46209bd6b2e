// Region kinds and schemes are parsed once and written back as the same strings; every
// construction is registered with a name, the paper section it implements and whether an
// instance can re-run it (region_kind.h, schemes.h, region_layout.h).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "decompose/region_kind.h"
#include "decompose/region_layout.h"
#include "decompose/schemes.h"

namespace isoquad {
namespace {

TEST(RegionKinds, NamesRoundTripAndClassify) {
  for (const char* name : {"sphere", "disk", "annulus", "pant", "loops-4", "loops-12", "genus-1-loops-0", "genus-5-loops-3"}) {
    auto k = RegionKind::parse(name);
    ASSERT_TRUE(k.ok()) << name << ": " << k.error;
    EXPECT_EQ(k.value.name(), name);
    // chi = 2 - 2g - b gives the same kind back
    EXPECT_EQ(RegionKind::classify(2 - 2 * k.value.genus - k.value.loops, size_t(k.value.loops)), k.value) << name;
  }
  EXPECT_TRUE(RegionKind::parse("pant").value.is(RegionClass::Pant));
  EXPECT_TRUE(RegionKind::parse("loops-7").value.is(RegionClass::LoopsN));
  EXPECT_EQ(RegionKind::classify(-2, 0), (RegionKind{RegionClass::Genus, 2, 0}));
}

TEST(RegionKinds, UnknownNamesAreRefusedByName) {
  for (const char* bad : {"", "pants", "loops-3", "loops-x", "genus-0-loops-2", "genus-1", "genus-1-loops-", "torus"}) {
    auto k = RegionKind::parse(bad);
    EXPECT_FALSE(k.ok()) << bad;
    EXPECT_NE(k.error.find(std::string("'") + bad + "'"), std::string::npos) << k.error;
  }
}

template <class E>
void expectRoundTrip(const std::set<std::string>& names) {
  std::set<std::string> seen;
  for (int i = 0; i < int(E::Count); ++i) {
    const std::string n = schemeName(E(i));
    seen.insert(n);
    auto back = parseScheme<E>(n);
    ASSERT_TRUE(back.has_value()) << n;
    EXPECT_EQ(int(*back), i) << n;
  }
  EXPECT_EQ(seen, names);
  EXPECT_FALSE(parseScheme<E>("no-such-scheme").has_value());
}

TEST(Schemes, EveryNameParsesBackToItsValue) {
  expectRoundTrip<PantScheme>({"hub-ring", "four-cuboid", "corner-grid"});
  expectRoundTrip<LoopsScheme>({"sectors", "pants"});
  expectRoundTrip<HubRule>({"config", "sharp", "shortest", "longest"});
  expectRoundTrip<HubSquare>({"auto", "curvature", "level"});
  expectRoundTrip<CuboidConstruction>({"harmonic-lines", "paper-maps"});
  EXPECT_EQ(knownSchemes<HubSquare>(), "auto, curvature, level");
}

TEST(RegionLayouts, EveryConstructionIsRegisteredOnceWithNameAndSection) {
  std::set<std::string> names;
  for (int i = 0; i < int(Construction::Count); ++i) {
    const ConstructionInfo info = regionLayout(Construction(i)).info();
    ASSERT_NE(info.name, nullptr);
    ASSERT_NE(info.section, nullptr);
    EXPECT_FALSE(std::string(info.section).empty()) << info.name;
    EXPECT_TRUE(names.insert(info.name).second) << "two constructions named " << info.name;
    EXPECT_TRUE(info.replayable) << info.name << ": every construction in this build re-runs on instances";
  }
  EXPECT_EQ(std::string(regionLayout(Construction::FourCuboidPant).info().name), "four-cuboid");
  EXPECT_EQ(std::string(regionLayout(Construction::Sectors).info().name), "sectors");
}

}  // namespace
}  // namespace isoquad
