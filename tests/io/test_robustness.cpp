// Every prefix and many single-byte corruptions of valid files must give either points or
// an InputError: never a crash, an out-of-bounds read (run under ASan) or another exception.
#include "io/io_test_util.hpp"
#include "io/io_util.hpp"
#include "sharplines/io.hpp"

#include <random>

using namespace sharplines;

namespace {

using Reader = io_detail::RawPoints (*)(std::string_view, const std::string&, const std::string&, const ReadOptions&);

io_detail::RawPoints read_text(std::string_view d, const std::string& f, const std::string&, const ReadOptions& o) {
  return io_detail::read_text_points(d, f, o);
}
io_detail::RawPoints read_obj(std::string_view d, const std::string& f, const std::string&, const ReadOptions& o) {
  return io_detail::read_obj_points(d, f, o);
}

// Tries every prefix and 300 corruptions; returns the point count of the intact file.
std::size_t survive_all(const std::string& bytes, Reader read, const std::string& property) {
  std::size_t whole = 0;
  auto attempt = [&](std::string_view d) {
    // A copy of exactly the prefix, so that ASan sees a read past its end.
    const std::unique_ptr<char[]> copy(new char[d.size() + 1]);
    std::copy(d.begin(), d.end(), copy.get());
    try {
      const auto raw = read(std::string_view(copy.get(), d.size()), "f", property, {});
      if (d.size() == bytes.size() && d == bytes) whole = raw.points.size();
    } catch (const InputError&) {
    }
  };
  for (std::size_t n = 0; n <= bytes.size(); ++n) attempt(std::string_view(bytes).substr(0, n));
  std::mt19937 rng(1);
  for (int i = 0; i < 300; ++i) {
    std::string m = bytes;
    m[rng() % m.size()] = static_cast<char>(rng() % 256);
    attempt(m);
  }
  return whole;
}

}  // namespace

TEST(Robustness, PlyPrefixesAndCorruptionsNeverCrash) {
  for (const char* name : {"be_float_odd.ply", "face_before_le.ply", "ascii_face_after.ply", "double_le.ply"}) {
    const std::string bytes = test::read_file(test::data_file(name));
    ASSERT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(survive_all(bytes, &io_detail::read_ply_points, "sharp"), 3u) << name;
  }
}

TEST(Robustness, PcdPrefixesAndCorruptionsNeverCrash) {
  for (const char* name : {"ascii.pcd", "binary.pcd"}) {
    const std::string bytes = test::read_file(test::data_file(name));
    EXPECT_EQ(survive_all(bytes, &io_detail::read_pcd_points, "label"), 3u) << name;
  }
}

TEST(Robustness, TextAndObjPrefixesNeverCrash) {
  EXPECT_EQ(survive_all(test::read_file(test::data_file("header.csv")), &read_text, ""), 3u);
  EXPECT_EQ(survive_all("v 1 2 3\nvn 0 0 1\nv 4 5 6 1\nf 1 2 3\n", &read_obj, ""), 2u);
}

TEST(Robustness, CurvePlyPrefixesNeverCrash) {
  test::TempDir dir;
  Curves c;
  c.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  c.curves.push_back(Curve{{0, 1, 2}, true, CurveKind::border});
  write_curves(dir / "c.ply", c);
  const std::string bytes = test::read_file(dir / "c.ply");
  // Every 7th prefix only (each goes through a file), then the whole file.
  for (std::size_t n = 0; n < bytes.size(); n += 7) {
    test::write_file(dir / "p.ply", bytes.substr(0, n));
    EXPECT_THROW(read_curves(dir / "p.ply"), InputError) << n;
  }
  EXPECT_EQ(read_curves(dir / "c.ply").segment_count(), 3u);
}
