#include "sharplines/atomic_file.hpp"

#include "sharplines/error.hpp"

#include "core/in_flight_temp_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include <unistd.h>

using namespace sharplines;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("sharplines_core_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void touch(const fs::path& p) { std::ofstream(p) << "partial"; }

// (Not "f" + std::to_string(i) + ".tmp": gcc 12 warns falsely on it, -Wrestrict.)
fs::path numbered(const fs::path& dir, int i) {
  fs::path p = dir / "f";
  p += std::to_string(i);
  p += ".tmp";
  return p;
}

}  // namespace

TEST(AtomicFile, WritesAndReplacesWithNoTemporaryLeft) {
  TempDir dir;
  write_file_atomically(dir.path / "a.txt", "first");
  write_file_atomically(dir.path / "a.txt", "second");
  EXPECT_EQ(slurp(dir.path / "a.txt"), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, MissingFolderIsAnInputErrorAndTouchesNothing) {
  TempDir dir;
  EXPECT_THROW(write_file_atomically(dir.path / "no" / "a.txt", "x"), InputError);
  EXPECT_THROW(write_file_atomically(dir.path, "x"), InputError);
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(AtomicFile, InFlightTemporariesAreRemovedOnRequestAndOnlyWhileListed) {
  TempDir dir;
  const fs::path a = dir.path / "a.tmp-1", b = dir.path / "b.tmp-1", later = dir.path / "c.tmp-1";
  touch(a);
  touch(b);
  touch(later);
  {
    const InFlightTempFile listed_a(a);
    {
      const InFlightTempFile listed_c(later);
    }  // c written and renamed: no longer listed
    const InFlightTempFile listed_b(b);
    remove_in_flight_temp_files();
  }
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
  EXPECT_TRUE(fs::exists(later));
  touch(a);
  remove_in_flight_temp_files();  // nothing listed any more
  EXPECT_TRUE(fs::exists(a));
}

TEST(AtomicFile, MoreThanThirtyTwoAtOnceAreNotListedButDoNoHarm) {
  TempDir dir;
  std::vector<std::unique_ptr<InFlightTempFile>> listed;
  for (int i = 0; i < 36; ++i) {
    const fs::path p = numbered(dir.path, i);
    touch(p);
    listed.push_back(std::make_unique<InFlightTempFile>(p));
  }
  remove_in_flight_temp_files();
  int left = 0;
  for (int i = 0; i < 36; ++i) left += fs::exists(numbered(dir.path, i));
  EXPECT_EQ(left, 4);
  listed.clear();
  // Slots are reused once free.
  const fs::path p = dir.path / "again.tmp";
  touch(p);
  const InFlightTempFile again(p);
  remove_in_flight_temp_files();
  EXPECT_FALSE(fs::exists(p));
}

// All or none: staged files appear only on commit(); a set destroyed before it, or one whose
// later write fails, leaves every target as it was and no temporary file.
TEST(StagedFiles, NothingAppearsUntilCommitAndAFailedRunWritesNothing) {
  TempDir dir;
  std::ofstream(dir.path / "a.txt") << "old a";
  {
    StagedFiles staged;
    staged.write(dir.path / "a.txt", "new a");
    staged.write(dir.path / "b.txt", "new b");
    EXPECT_EQ(staged.size(), 2u);
    EXPECT_EQ(slurp(dir.path / "a.txt"), "old a");
    EXPECT_FALSE(fs::exists(dir.path / "b.txt"));
    // A late failure: the third output's folder is missing.
    EXPECT_THROW(staged.write(dir.path / "missing" / "c.txt", "c"), InputError);
  }  // destroyed uncommitted, as when the exception leaves the command
  EXPECT_EQ(slurp(dir.path / "a.txt"), "old a");
  EXPECT_FALSE(fs::exists(dir.path / "b.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 1);

  StagedFiles staged;
  staged.write(dir.path / "a.txt", "first");
  staged.write(dir.path / "b.txt", "new b");
  staged.write(dir.path / "a.txt", "second");  // the same target twice: the last content
  staged.commit();
  EXPECT_EQ(staged.size(), 0u);
  EXPECT_EQ(slurp(dir.path / "a.txt"), "second");
  EXPECT_EQ(slurp(dir.path / "b.txt"), "new b");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 2);
}

// A folder removed between the write and the commit fails the commit before any rename.
TEST(StagedFiles, CommitChecksEveryFolderBeforeRenamingAny) {
  TempDir dir;
  fs::create_directory(dir.path / "sub");
  StagedFiles staged;
  staged.write(dir.path / "a.txt", "a");
  staged.write(dir.path / "sub" / "b.txt", "b");
  fs::remove_all(dir.path / "sub");
  EXPECT_THROW(staged.commit(), InputError);
  staged.discard();
  EXPECT_FALSE(fs::exists(dir.path / "a.txt"));
  EXPECT_TRUE(fs::is_empty(dir.path));
}
