// family_drift LANDMARKS.json QUADS_DIR [REFERENCE_STEM]: the drift of a family's named
// landmarks across its quad meshes (quads/family_checks.h: same-index vertex vs the
// instance's own landmark, in mean edge lengths). Quads are QUADS_DIR/<mesh stem>.obj.
#include <cstdio>
#include <string>
#include <vector>

#include "family_quads.h"
#include "quads/family_checks.h"

int main(int argc, char** argv) {
  using namespace isoquad;
  if (argc < 3) return std::fprintf(stderr, "usage: family_drift LANDMARKS.json QUADS_DIR [REFERENCE_STEM]\n"), 2;
  try {
    nlohmann::json doc = bench::readJsonFile(argv[1]);
    std::vector<QuadMesh> meshes;
    std::vector<std::vector<std::array<double, 3>>> marks;
    std::vector<std::string> names, landmark_names;
    size_t reference = 0;
    for (const auto& inst : doc.at("instances")) {
      const std::string stem = meshStem(inst.at("mesh").get<std::string>());
      if (argc > 3 && stem == argv[3]) reference = meshes.size();
      meshes.push_back(bench::readInstanceQuads(argv[2], stem));
      names.push_back(stem);
      std::vector<std::array<double, 3>> pts;
      landmark_names.clear();
      for (auto it = inst.at("points").begin(); it != inst.at("points").end(); ++it) {
        landmark_names.push_back(it.key());
        pts.push_back({(*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>()});
      }
      marks.push_back(pts);
    }
    std::vector<const QuadMesh*> ptrs;
    for (auto& m : meshes) ptrs.push_back(&m);
    LandmarkDrift d = landmarkDrift(ptrs, marks, reference);
    std::printf("%zu instances, %zu landmarks, reference %s\n", meshes.size(), landmark_names.size(), names[reference].c_str());
    for (size_t l = 0; l < landmark_names.size(); ++l) {
      double mx = 0, sum = 0;
      for (auto& row : d.drift) mx = std::max(mx, row[l]), sum += row[l];
      std::printf("  %-16s max %.3f mean %.3f edge lengths\n", landmark_names[l].c_str(), mx, sum / double(d.drift.size()));
    }
    std::printf("drift max %.3f mean %.3f edge lengths (worst: %s at %s)\n", d.max, d.mean, landmark_names[d.worst_landmark].c_str(),
                names[d.worst_instance].c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "family_drift: %s\n", e.what());
    return 1;
  }
  return 0;
}
