// check_report_page PAGE.html MIN_PICTURES [TEXT...]: passes when the page names at least
// MIN_PICTURES pictures, each a PNG next to it that decodes and shows something (at least 2 %
// of its pixels not background white, at least 3 distinct colours; a shaded mesh picture --
// layout, reference, worst -- at least 32), and contains every TEXT.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <stb/stb_image.h>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: check_report_page PAGE.html MIN_PICTURES [TEXT...]\n");
    return 2;
  }
  const std::filesystem::path page(argv[1]);
  std::ifstream in(page);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read\n", argv[1]);
    return 1;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string html = ss.str();
  int failures = 0, pictures = 0;
  for (size_t at = html.find("<img src=\""); at != std::string::npos; at = html.find("<img src=\"", at + 1)) {
    const size_t b = at + 10, e = html.find('"', b);
    const std::string name = html.substr(b, e - b);
    const std::string path = (page.parent_path() / name).string();
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 3);
    if (!px) {
      std::fprintf(stderr, "%s: not a readable PNG (%s)\n", path.c_str(), stbi_failure_reason());
      ++failures;
      continue;
    }
    size_t ink = 0;
    std::set<unsigned> colours;
    for (int i = 0; i < w * h; ++i) {
      const unsigned c = unsigned(px[3 * i]) << 16 | unsigned(px[3 * i + 1]) << 8 | px[3 * i + 2];
      ink += c != 0xffffff;
      if (colours.size() < 64) colours.insert(c);
    }
    stbi_image_free(px);
    const double share = double(ink) / double(w * h);
    std::printf("%s: %dx%d, %.1f %% drawn, %s%zu colours\n", name.c_str(), w, h, 100 * share,
                colours.size() >= 64 ? ">= " : "", colours.size());
    const bool shaded = name.rfind("layout", 0) == 0 || name.rfind("reference", 0) == 0 || name.rfind("worst", 0) == 0;
    if (share < 0.02 || colours.size() < (shaded ? 32u : 3u)) {
      std::fprintf(stderr, "%s: next to empty\n", path.c_str());
      ++failures;
    }
    ++pictures;
  }
  if (pictures < std::atoi(argv[2])) {
    std::fprintf(stderr, "%s: %d pictures, expected at least %s\n", argv[1], pictures, argv[2]);
    ++failures;
  }
  for (int i = 3; i < argc; ++i)
    if (html.find(argv[i]) == std::string::npos) {
      std::fprintf(stderr, "%s: does not contain \"%s\"\n", argv[1], argv[i]);
      ++failures;
    }
  if (failures) return 1;
  std::printf("report page ok: %d pictures\n", pictures);
  return 0;
}
