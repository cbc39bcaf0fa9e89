#include "sharplines/atomic_file.hpp"

#include "sharplines/error.hpp"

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

TEST(AtomicFile, MoreThanSixteenAtOnceAreNotListedButDoNoHarm) {
  TempDir dir;
  std::vector<std::unique_ptr<InFlightTempFile>> listed;
  for (int i = 0; i < 20; ++i) {
    const fs::path p = numbered(dir.path, i);
    touch(p);
    listed.push_back(std::make_unique<InFlightTempFile>(p));
  }
  remove_in_flight_temp_files();
  int left = 0;
  for (int i = 0; i < 20; ++i) left += fs::exists(numbered(dir.path, i));
  EXPECT_EQ(left, 4);
  listed.clear();
  // Slots are reused once free.
  const fs::path p = dir.path / "again.tmp";
  touch(p);
  const InFlightTempFile again(p);
  remove_in_flight_temp_files();
  EXPECT_FALSE(fs::exists(p));
}
