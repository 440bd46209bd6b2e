#pragma once
// A build's quads folder (`isoquad build --quads-out DIR`) is written as a unit. The build fills
// a fresh sibling folder ".DIR.iqbuild-<host>-<pid>", adds manifest.json (every file of this
// build with its size, and the instances that failed), then swaps it in for DIR with one
// rename (renameat2 RENAME_EXCHANGE) and removes the earlier folder. DIR is thus always absent,
// an earlier complete build or this one, never a mix; an interrupted build leaves DIR as it
// was. Because the swap replaces the whole folder, DIR must be new, empty, or a quads folder of
// an earlier build (it has a manifest.json): anything else is refused, never deleted.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "util/params_csv.h"

namespace isoquad {

struct QuadsManifest {
  struct File {
    std::string name;     // in the folder
    uintmax_t bytes = 0;
  };
  struct Failure {
    size_t row = 0;       // line in the source params.csv
    std::string mesh;     // as written there
    std::string error;
  };
  std::string source;                       // the params.csv the build read
  std::string build;                        // "<host>-<pid>-<unix seconds>": tells builds apart
  std::string table = "params.csv";         // the quad files with their parameters
  std::vector<File> files;                  // every file of the build (manifest.json aside)
  std::vector<Failure> failed;              // instances missing from the table
  std::optional<std::string> connectivity;  // first connectivity difference, if any
};

class QuadsFolderWriter {
 public:
  // Prepares the staging folder for `dir`; removes staging folders that builds of `dir` killed
  // on this host left behind. Throws InputError naming `dir` when it cannot be replaced.
  explicit QuadsFolderWriter(std::string dir);
  // Removes the staging folder unless committed.
  ~QuadsFolderWriter();
  QuadsFolderWriter(const QuadsFolderWriter&) = delete;
  QuadsFolderWriter& operator=(const QuadsFolderWriter&) = delete;

  // The folder to write this build's files into.
  const std::string& staging() const { return staging_; }
  const std::string& dir() const { return dir_; }
  // Lists the staging folder's files into `manifest`, writes manifest.json there and swaps the
  // folder in for dir(). Throws std::runtime_error naming dir() on failure.
  void commit(QuadsManifest manifest);

 private:
  std::string dir_, staging_;
  bool committed_ = false;
};

// Returns the manifest of `folder`, or nothing when it has no manifest.json; throws InputError
// for an unreadable one.
std::optional<QuadsManifest> readQuadsManifest(const std::string& folder);
// Returns the problems of using table `t` (read from a quads folder with `manifest`) as exactly
// that build's files: the table and every mesh must be files of the manifest with their sizes;
// each failed instance of the build is one problem unless `allow_failed`.
std::vector<std::string> checkQuadsTable(const FamilyTable& t, const QuadsManifest& manifest, bool allow_failed);

}  // namespace isoquad
