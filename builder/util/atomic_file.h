#pragma once
// Files that appear complete or not at all. Every file the builder writes goes through an
// AtomicFile: the writer fills a temporary file in the same folder (so the final rename stays on
// one file system), commit() flushes it to disk (fsync) and renames it over the final name. A
// reader, or a program that has the old file memory-mapped, sees either the old file or the new
// one, never a truncated or half-rewritten one: rename keeps the old inode alive for whoever has
// it open. The runtime's GLB/OBJ file exports (runtime/file_export.cpp) do the same in plain libc.
#include <cstddef>
#include <string>

namespace isoquad {

class AtomicFile {
 public:
  // Picks a free temporary name for `path` and creates it empty: ".<name>.iqtmp-<host>-<pid>-<k><.ext>"
  // in the folder of `path`, keeping the extension for writers that choose the format by it.
  // Temporaries of `path` that a killed process of this host left are removed first. Throws
  // std::runtime_error naming `path` when the folder is not writable.
  explicit AtomicFile(std::string path);
  // Removes the temporary unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The temporary file to write (write it by any means, and close it before commit()).
  const std::string& temp() const { return temp_; }
  // The final name.
  const std::string& path() const { return path_; }
  // Syncs the temporary to disk and renames it to path(); syncs the folder. Throws
  // std::runtime_error naming path() on failure, and Interrupted (util/interrupt.h) when an
  // interrupt was requested meanwhile (the temporary is removed, the old file stays).
  void commit();

 private:
  std::string path_, temp_;
  int slot_ = -1;  // registration for removal on a fatal signal (util/interrupt.h)
  bool committed_ = false;
};

// Writes `size` bytes at `data` to `path` through an AtomicFile.
void writeFileAtomically(const std::string& path, const void* data, size_t size);
// Returns true when `filename` (no folder) is a temporary name made by AtomicFile.
bool isAtomicTemporaryName(const std::string& filename);
// This host's name as temporary and staging names carry it ('-' and '/' replaced by '_').
std::string hostTag();
// True when process `pid` of this host is alive.
bool processAlive(long pid);
// Flushes a folder's entries to disk (after renames in it); errors are ignored (best effort:
// some file systems cannot sync a folder).
void syncFolder(const std::string& folder);

}  // namespace isoquad
