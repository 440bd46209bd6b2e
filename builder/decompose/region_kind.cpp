// Region kinds to and from their recorded names (region_kind.h).
#include "decompose/region_kind.h"

#include <cstdlib>

namespace isoquad {

RegionKind RegionKind::classify(long euler, size_t loops) {
  RegionKind k;
  k.loops = int(loops);
  const long twice_genus = 2 - euler - long(loops);
  if (twice_genus != 0) {
    k.cls = RegionClass::Genus, k.genus = int(twice_genus / 2);
    return k;
  }
  k.cls = loops == 0 ? RegionClass::Sphere : loops == 1 ? RegionClass::Disk : loops == 2 ? RegionClass::Annulus
        : loops == 3 ? RegionClass::Pant : RegionClass::LoopsN;
  return k;
}

std::string RegionKind::name() const {
  switch (cls) {
    case RegionClass::Sphere: return "sphere";
    case RegionClass::Disk: return "disk";
    case RegionClass::Annulus: return "annulus";
    case RegionClass::Pant: return "pant";
    case RegionClass::LoopsN: return "loops-" + std::to_string(loops);
    case RegionClass::Genus: return "genus-" + std::to_string(genus) + "-loops-" + std::to_string(loops);
    case RegionClass::Count: break;
  }
  return "?";
}

Result<RegionKind> RegionKind::parse(const std::string& s) {
  using R = Result<RegionKind>;
  // A non-negative decimal at s[at..], up to `end` (or the string's end); -1 if none.
  auto number = [&](size_t at, size_t end) -> long {
    if (end == std::string::npos) end = s.size();
    if (at >= end || end - at > 6) return -1;
    for (size_t i = at; i < end; ++i)
      if (s[i] < '0' || s[i] > '9') return -1;
    return std::strtol(s.c_str() + at, nullptr, 10);
  };
  RegionKind k;
  for (RegionClass c : {RegionClass::Sphere, RegionClass::Disk, RegionClass::Annulus, RegionClass::Pant}) {
    k = classify(2 - int(c) - 0, size_t(c));  // genus 0 with int(c) loops
    if (s == k.name()) return R::success(k);
  }
  if (s.rfind("loops-", 0) == 0) {
    const long n = number(6, std::string::npos);
    if (n >= 4) return R::success(classify(2 - n, size_t(n)));
  } else if (s.rfind("genus-", 0) == 0) {
    const size_t dash = s.find("-loops-", 6);
    const long g = number(6, dash), n = dash == std::string::npos ? -1 : number(dash + 7, std::string::npos);
    if (g >= 1 && n >= 0) return R::success(classify(2 - 2 * g - n, size_t(n)));
  }
  return R::failure("region kind '" + s + "' is unknown (known: sphere, disk, annulus, pant, loops-N with N >= 4, genus-G-loops-N with G >= 1)");
}

}  // namespace isoquad
