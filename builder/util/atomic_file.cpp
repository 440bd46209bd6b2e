// Temporary name, fsync, rename: the POSIX recipe for a file that is complete or absent.
#include "util/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "util/interrupt.h"

namespace isoquad {
namespace {

const char kMarker[] = ".iqtmp-";

std::string folderOf(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

std::string errorText(const std::string& path, const std::string& what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

// Unlinks "<prefix><pid>-<k><ext>" entries of `dir` whose process is gone (a SIGKILL mid-write).
void removeStaleTemporaries(const std::string& dir, const std::string& prefix, const std::string& ext) {
  DIR* d = ::opendir(dir.empty() ? "." : dir.c_str());
  if (!d) return;
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() <= prefix.size() + ext.size() || n.compare(0, prefix.size(), prefix) != 0 ||
        n.compare(n.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    char* end = nullptr;
    const long pid = std::strtol(n.c_str() + prefix.size(), &end, 10);
    if (*end != '-' || processAlive(pid)) continue;
    ::unlink((dir + n).c_str());
  }
  ::closedir(d);
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const auto slash = path_.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path_.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path_ : path_.substr(slash + 1);
  if (name.empty()) throw std::runtime_error(path_ + ": not a file name");
  const auto dot = name.find_last_of('.');
  const std::string ext = dot == std::string::npos || dot == 0 ? "" : name.substr(dot);
  const std::string prefix = "." + name + kMarker + hostTag() + "-";
  removeStaleTemporaries(dir, prefix, ext);
  for (int k = 0; k < 1000; ++k) {
    temp_ = dir + prefix + std::to_string(::getpid()) + "-" + std::to_string(k) + ext;
    slot_ = registerTemporary(temp_);  // before it exists: a signal now finds nothing to unlink
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return;
    }
    const int e = errno;
    unregisterTemporary(slot_);
    slot_ = -1;
    if (e != EEXIST) {
      errno = e;
      throw std::runtime_error(errorText(path_, "cannot write (a temporary file in " + folderOf(path_) + ")"));
    }
  }
  throw std::runtime_error(path_ + ": cannot write: no free temporary name");
}

AtomicFile::~AtomicFile() {
  if (!committed_) ::unlink(temp_.c_str());
  unregisterTemporary(slot_);
}

void AtomicFile::commit() {
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(errorText(path_, "the temporary file vanished"));
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) throw std::runtime_error(errorText(path_, "cannot sync to disk"));
  if (interruptRequested())
    throw Interrupted(path_ + ": not written (" + signalName(interruptSignal()) + ")");
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) throw std::runtime_error(errorText(path_, "cannot replace"));
  committed_ = true;
  unregisterTemporary(slot_);
  slot_ = -1;
  syncFolder(folderOf(path_));
}

void writeFileAtomically(const std::string& path, const void* data, size_t size) {
  AtomicFile file(path);
  FILE* f = std::fopen(file.temp().c_str(), "wb");
  if (!f) throw std::runtime_error(errorText(path, "cannot write"));
  const bool ok = std::fwrite(data, 1, size, f) == size;
  if ((std::fclose(f) != 0) | !ok) throw std::runtime_error(errorText(path, "write failed"));
  file.commit();
}

bool isAtomicTemporaryName(const std::string& filename) {
  return filename.size() > 1 && filename[0] == '.' && filename.find(kMarker) != std::string::npos;
}

std::string hostTag() {
  char b[256] = {};
  if (::gethostname(b, sizeof b - 1) != 0 || !b[0]) return "host";
  for (char* c = b; *c; ++c)
    if (*c == '/' || *c == '-') *c = '_';  // '-' separates the host from the pid in names
  return b;
}

bool processAlive(long pid) { return pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM); }

void syncFolder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace isoquad
