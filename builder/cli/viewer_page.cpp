#include "cli/viewer_page.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "util/atomic_file.h"

namespace fs = std::filesystem;

namespace isoquad::cli {
namespace {

// The page and the scripts it loads, as the `viewer` target stages them.
const char* const kPage = "index.html";
const char* const kScripts[] = {"viewer.js", "rom_model.js", "isoquad_wasm.js", "three.module.js", "three.core.js",
                                "OrbitControls.js"};
// Markers of viewer/index.html that the page assembly replaces.
const std::string kConfigMarker = "<!-- isoquad:config -->";
const std::string kImportMapOpen = "<script type=\"importmap\">", kScriptClose = "</script>";
const std::string kWasmScript = "<script src=\"isoquad_wasm.js\"></script>";
// three.module.js imports its core by a relative path, which a data: URL cannot resolve.
const std::string kThreeCoreImport = "from './three.core.js'";

bool hasViewerFiles(const fs::path& dir) {
  if (!fs::is_regular_file(dir / kPage)) return false;
  for (const char* s : kScripts)
    if (!fs::is_regular_file(dir / s)) return false;
  return true;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

std::string dataUrl(const std::string& javascript) { return "data:text/javascript;base64," + base64(javascript); }

// JSON text safe inside a <script> element ("</script>" in a name cannot close it).
std::string scriptJson(const nlohmann::json& j) {
  std::string s = j.dump();
  for (size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3) s.replace(at, 2, "<\\/");
  return s;
}

// Replaces the one occurrence of `marker` in the page, or throws: the staged page is not the
// one this command was built with.
void replaceOnce(std::string& page, const std::string& marker, const std::string& with, const fs::path& where) {
  const size_t at = page.find(marker);
  if (at == std::string::npos)
    throw std::runtime_error(where.string() + ": no '" + marker + "' in the page; rebuild the `viewer` target");
  page.replace(at, marker.size(), with);
}

}  // namespace

std::string findViewerFiles() {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("ISOQUAD_VIEWER_DIR"); env && *env) tried.emplace_back(env);
  // An installed CLI's own prefix before the build tree it was built in: the installed files
  // are the ones that match it, and the build tree may have moved on or be gone.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) tried.push_back(exe.parent_path().parent_path() / "share" / "isoquad" / "viewer");
#ifdef ISOQUAD_VIEWER_STAGE
  tried.emplace_back(ISOQUAD_VIEWER_STAGE);
#endif
  std::string places;
  for (const fs::path& p : tried) {
    if (hasViewerFiles(p)) return p.string();
    places += "\n  " + p.string();
  }
  throw std::runtime_error("the viewer's files (page, WebAssembly runtime, three.js) are in none of:" + places +
                           "\nbuild them with `cmake --build build --target viewer` (needs emscripten and "
                           "tools/node_modules/three: scripts/setup-debian.sh), or set ISOQUAD_VIEWER_DIR");
}

std::vector<std::string> writeViewer(const std::string& files, const std::string& model, const std::string& dir,
                                     bool single_file) {
  const fs::path from(files), out(dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw std::runtime_error(dir + ": cannot create the folder (" + ec.message() + ")");
  const std::string name = fs::path(model).filename().string();
  const std::string rom = readText(model);
  std::string page = readText(from / kPage);
  std::vector<std::string> written;
  auto write = [&](const std::string& filename, const std::string& text) {
    const std::string path = (out / filename).string();
    writeFileAtomically(path, text.data(), text.size());
    written.push_back(path);
  };
  nlohmann::json config = {{"model", name}, {"title", name}};
  if (!single_file) {
    replaceOnce(page, kConfigMarker, "<script>window.ISOQUAD_CONFIG = " + scriptJson(config) + ";</script>",
                from / kPage);
    for (const char* s : kScripts) write(s, readText(from / s));
    if (fs::is_regular_file(from / "LICENSE")) write("three.js-LICENSE", readText(from / "LICENSE"));
    write(name, rom);
    write(kPage, page);
    return written;
  }
  // One file: the modules become data: URLs in the import map (bare names only, so none needs
  // a base URL), the runtime a data: URL classic script, the model a base64 string.
  std::string three = readText(from / "three.module.js");
  size_t rewritten = 0;
  for (size_t at = 0; (at = three.find(kThreeCoreImport, at)) != std::string::npos; ++rewritten)
    three.replace(at, kThreeCoreImport.size(), "from 'three/core'");
  if (!rewritten)
    throw std::runtime_error((from / "three.module.js").string() + ": no import of ./three.core.js; this three.js "
                             "build is not the one the viewer was written for");
  nlohmann::json imports = {{"three", dataUrl(three)},
                            {"three/core", dataUrl(readText(from / "three.core.js"))},
                            {"three/addons/OrbitControls.js", dataUrl(readText(from / "OrbitControls.js"))},
                            {"isoquad/rom_model", dataUrl(readText(from / "rom_model.js"))},
                            {"isoquad/viewer", dataUrl(readText(from / "viewer.js"))}};
  const size_t open = page.find(kImportMapOpen);
  const size_t close = open == std::string::npos ? open : page.find(kScriptClose, open);
  if (close == std::string::npos)
    throw std::runtime_error((from / kPage).string() + ": no import map in the page; rebuild the `viewer` target");
  page.replace(open + kImportMapOpen.size(), close - open - kImportMapOpen.size(),
               scriptJson(nlohmann::json{{"imports", imports}}));
  replaceOnce(page, kWasmScript, "<script src=\"" + dataUrl(readText(from / "isoquad_wasm.js")) + "\"></script>",
              from / kPage);
  replaceOnce(page, kConfigMarker,
              "<script>window.ISOQUAD_CONFIG = " + scriptJson(config) + ";\nwindow.ISOQUAD_ROM_BASE64 = \"" +
                  base64(rom) + "\";</script>",
              from / kPage);
  write(kPage, page);
  return written;
}

}  // namespace isoquad::cli
