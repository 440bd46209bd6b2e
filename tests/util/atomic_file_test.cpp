#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/mman.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include "util/atomic_file.h"
#include "util/interrupt.h"

using namespace isoquad;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / "isoquad_util_test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Names in `dir` other than `keep`.
std::vector<std::string> others(const fs::path& dir, const std::string& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST(AtomicFile, CommitReplacesWhileAReaderKeepsTheOldBytes) {
  const fs::path dir = scratch("replace"), path = dir / "model.iqrom";
  put(path, "old contents, long enough to map");
  const int fd = ::open(path.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  const size_t size = fs::file_size(path);
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ASSERT_NE(map, MAP_FAILED);
  {
    AtomicFile f(path.string());
    put(f.temp(), "new");
    f.commit();
  }
  EXPECT_EQ(slurp(path), "new");
  EXPECT_EQ(std::string(static_cast<const char*>(map), size), "old contents, long enough to map");
  ::munmap(map, size);
  ::close(fd);
  EXPECT_TRUE(others(dir, "model.iqrom").empty());
}

TEST(AtomicFile, WithoutCommitTheOldFileStaysAndTheTemporaryGoes) {
  const fs::path dir = scratch("abandon"), path = dir / "part.obj";
  put(path, "complete");
  {
    AtomicFile f(path.string());
    put(f.temp(), "v 1 2");  // a writer that failed midway
  }
  EXPECT_EQ(slurp(path), "complete");
  EXPECT_TRUE(others(dir, "part.obj").empty());
}

TEST(AtomicFile, TemporaryIsHiddenInTheSameFolderWithTheExtension) {
  const fs::path dir = scratch("names");
  AtomicFile f((dir / "layout.glb").string());
  const fs::path t(f.temp());
  EXPECT_EQ(t.parent_path(), dir);
  EXPECT_EQ(t.extension(), ".glb");
  EXPECT_TRUE(isAtomicTemporaryName(t.filename().string()));
  EXPECT_FALSE(isAtomicTemporaryName("layout.glb"));
  EXPECT_FALSE(isAtomicTemporaryName(".hidden.obj"));
  AtomicFile g((dir / "layout.glb").string());  // a second writer gets its own temporary
  EXPECT_NE(g.temp(), f.temp());
}

TEST(AtomicFile, RemovesTemporariesOfDeadProcessesOfThisHostOnly) {
  const fs::path dir = scratch("stale");
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ::waitpid(dead, nullptr, 0);
  const std::string me = std::to_string(::getpid()), gone = std::to_string(dead);
  const std::string stale = ".x.obj.iqtmp-" + hostTag() + "-" + gone + "-0.obj",
                    live = ".x.obj.iqtmp-" + hostTag() + "-" + me + "-7.obj",
                    other_host = ".x.obj.iqtmp-elsewhere-" + gone + "-0.obj",
                    other_file = ".y.obj.iqtmp-" + hostTag() + "-" + gone + "-0.obj";
  for (const auto& n : {stale, live, other_host, other_file}) put(dir / n, "partial");
  {
    AtomicFile f((dir / "x.obj").string());
    put(f.temp(), "v 0 0 0\n");
    f.commit();
  }
  EXPECT_FALSE(fs::exists(dir / stale));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / other_host));
  EXPECT_TRUE(fs::exists(dir / other_file));
}

TEST(AtomicFile, UnwritableFolderNamesTheFile) {
  try {
    AtomicFile f("/nonexistent_isoquad_dir/out.obj");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_isoquad_dir/out.obj: cannot write"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, BytesHelperWritesExactly) {
  const fs::path dir = scratch("bytes"), path = dir / "b.bin";
  const std::string bytes("a\0b\nc", 5);
  writeFileAtomically(path.string(), bytes.data(), bytes.size());
  EXPECT_EQ(slurp(path), bytes);
}

// Outside a cooperative scope a signal removes the temporary being written and ends the process.
TEST(Interrupt, FatalSignalRemovesTheTemporaries) {
  const fs::path dir = scratch("fatal");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    installInterruptHandler();
    AtomicFile f((dir / "rom.iqrom").string());
    put(f.temp(), "half");
    ::raise(SIGTERM);
    ::_exit(3);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_TRUE(others(dir, "").empty());
}

// Inside one the signal only sets the flag: the commit refuses and the temporary is removed.
TEST(Interrupt, CooperativeSignalStopsTheCommit) {
  const fs::path dir = scratch("cooperative");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    installInterruptHandler();
    CooperativeInterrupts scope;
    ::raise(SIGINT);
    if (!interruptRequested() || interruptSignal() != SIGINT) ::_exit(4);
    try {
      AtomicFile f((dir / "part.obj").string());
      put(f.temp(), "v 0 0 0\n");
      f.commit();
      ::_exit(5);
    } catch (const Interrupted&) {
    }
    ::_exit(fs::is_empty(dir) ? 0 : 6);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}
