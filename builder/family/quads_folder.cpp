// The staging folder, the manifest and the swap.
#include "family/quads_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "util/atomic_file.h"
#include "util/input_error.h"

namespace fs = std::filesystem;

namespace isoquad {
namespace {

const char kManifest[] = "manifest.json";
const char kStagingMarker[] = ".iqbuild-";

// "a/b/q/" -> "a/b/q"; "q" stays.
std::string withoutTrailingSlash(std::string p) {
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

// Removes ".<name>.iqbuild-<host>-<pid>" siblings of `dir` whose process on this host is gone.
void removeStaleStaging(const fs::path& parent, const std::string& name, const std::string& host) {
  const std::string prefix = "." + name + kStagingMarker + host + "-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent.empty() ? fs::path(".") : parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.compare(0, prefix.size(), prefix) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(n.c_str() + prefix.size(), &end, 10);
    if (*end || processAlive(pid)) continue;
    std::error_code rm;
    fs::remove_all(e.path(), rm);
    if (!rm) std::fprintf(stderr, "isoquad: removed %s, left by an interrupted build\n", e.path().c_str());
  }
}

// Swaps folder `from` in for `to` (which exists); `from` then holds the old folder.
bool swapFolders(const std::string& from, const std::string& to) {
#ifdef RENAME_EXCHANGE
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) return true;
  if (errno != EINVAL && errno != ENOSYS) return false;
#endif
  // No atomic exchange on this file system: two renames, with a moment where `to` is absent.
  const std::string aside = from + ".old";
  if (std::rename(to.c_str(), aside.c_str()) != 0) return false;
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    std::rename(aside.c_str(), to.c_str());
    return false;
  }
  return std::rename(aside.c_str(), from.c_str()) == 0;
}

nlohmann::json toJson(const QuadsManifest& m) {
  nlohmann::json files = nlohmann::json::array(), failed = nlohmann::json::array();
  for (const auto& f : m.files) files.push_back({{"name", f.name}, {"bytes", f.bytes}});
  for (const auto& f : m.failed) failed.push_back({{"row", f.row}, {"mesh", f.mesh}, {"error", f.error}});
  return {{"format", "isoquad-quads"}, {"version", 1},          {"source", m.source},
          {"build", m.build},          {"table", m.table},      {"files", files},
          {"failed", failed},          {"connectivity", m.connectivity ? nlohmann::json(*m.connectivity) : nullptr}};
}

}  // namespace

QuadsFolderWriter::QuadsFolderWriter(std::string dir) : dir_(withoutTrailingSlash(std::move(dir))) {
  const fs::path d(dir_);
  const std::string name = d.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw InputError(dir_, "name the quads folder itself (e.g. out/quads), not '" + dir_ + "'");
  std::error_code ec;
  if (fs::exists(d, ec)) {
    if (!fs::is_directory(d, ec)) throw InputError(dir_, "exists and is not a folder");
    const bool empty = fs::is_empty(d, ec);
    if (!empty && !fs::exists(d / kManifest, ec))
      throw InputError(dir_, "exists and is not a quads folder of an earlier build (no manifest.json); the build "
                             "replaces the whole folder, so give a new or empty one");
  }
  const std::string host = hostTag();
  removeStaleStaging(d.parent_path(), name, host);
  staging_ = (d.parent_path() / ("." + name + kStagingMarker + host + "-" + std::to_string(::getpid()))).string();
  fs::remove_all(staging_, ec);
  if (!fs::create_directories(staging_, ec) || ec)
    throw InputError(dir_, "cannot create the folder " + staging_ + ": " + ec.message());
}

QuadsFolderWriter::~QuadsFolderWriter() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void QuadsFolderWriter::commit(QuadsManifest m) {
  m.files.clear();
  std::error_code ec;
  std::map<std::string, uintmax_t> sizes;  // sorted names: the manifest does not depend on thread order
  for (const auto& e : fs::directory_iterator(staging_)) {
    const std::string n = e.path().filename().string();
    if (n == kManifest || isAtomicTemporaryName(n) || !e.is_regular_file()) continue;
    sizes[n] = e.file_size();
  }
  for (const auto& [n, b] : sizes) m.files.push_back({n, b});
  char build[64];
  std::snprintf(build, sizeof build, "-%ld-%lld", long(::getpid()), (long long)std::time(nullptr));
  m.build = hostTag() + build;
  const std::string text = toJson(m).dump(1) + "\n";
  writeFileAtomically((fs::path(staging_) / kManifest).string(), text.data(), text.size());
  syncFolder(staging_);
  const bool existed = fs::exists(dir_, ec);
  if (!existed ? std::rename(staging_.c_str(), dir_.c_str()) != 0 : !swapFolders(staging_, dir_))
    throw std::runtime_error(dir_ + ": cannot move the new quads folder in: " + std::strerror(errno));
  committed_ = true;
  syncFolder(fs::path(dir_).parent_path().empty() ? "." : fs::path(dir_).parent_path().string());
  if (existed) fs::remove_all(staging_, ec);  // the earlier build's folder, swapped out
}

std::optional<QuadsManifest> readQuadsManifest(const std::string& folder) {
  const fs::path p = fs::path(folder.empty() ? "." : folder) / kManifest;
  std::error_code ec;
  if (!fs::exists(p, ec)) return std::nullopt;
  std::ifstream in(p);
  QuadsManifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != "isoquad-quads") throw std::runtime_error("not an isoquad quads manifest");
    m.source = j.at("source").get<std::string>();
    m.build = j.at("build").get<std::string>();
    m.table = j.at("table").get<std::string>();
    for (const auto& f : j.at("files")) m.files.push_back({f.at("name").get<std::string>(), f.at("bytes").get<uintmax_t>()});
    for (const auto& f : j.at("failed"))
      m.failed.push_back({f.at("row").get<size_t>(), f.at("mesh").get<std::string>(), f.at("error").get<std::string>()});
    if (!j.at("connectivity").is_null()) m.connectivity = j.at("connectivity").get<std::string>();
  } catch (const std::exception& e) {
    throw InputError(p.string(), std::string("unreadable quads manifest: ") + e.what());
  }
  return m;
}

std::vector<std::string> checkQuadsTable(const FamilyTable& t, const QuadsManifest& m, bool allow_failed) {
  std::vector<std::string> out;
  std::map<std::string, uintmax_t> files;
  for (const auto& f : m.files) files[f.name] = f.bytes;
  auto check = [&](const std::string& what, const std::string& path) {
    const std::string name = fs::path(path).filename().string();
    const bool here = fs::path(path).parent_path() == fs::path(t.csv_path).parent_path();
    auto it = files.find(name);
    std::error_code ec;
    const uintmax_t size = fs::file_size(path, ec);
    if (!here || it == files.end())
      out.push_back(what + ": not a file of the build that wrote this folder (manifest.json, build " + m.build + ")");
    else if (ec)
      out.push_back(what + ": listed in manifest.json but missing (" + ec.message() + ")");
    else if (size != it->second)
      out.push_back(what + ": " + std::to_string(size) + " bytes, manifest.json says " + std::to_string(it->second) +
                    " (changed since the build)");
  };
  check(fs::path(t.csv_path).filename().string(), t.csv_path);
  for (const auto& in : t.instances) check("line " + std::to_string(in.row) + " (" + in.mesh_cell + ")", in.mesh);
  if (!allow_failed)
    for (const auto& f : m.failed)
      out.push_back("instance " + f.mesh + " (line " + std::to_string(f.row) + " of " + m.source +
                    ") failed in the build and is missing from this table: " + f.error);
  return out;
}

}  // namespace isoquad
