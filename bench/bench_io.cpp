// Reading speed of the point formats at 1,000,000 points (files written once into /tmp).
#include "sharplines/io.hpp"

#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

using namespace sharplines;

namespace {

constexpr std::size_t kPoints = 1'000'000;

PointCloud random_cloud() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  PointCloud c;
  c.points.resize(kPoints);
  for (Vec3& p : c.points) p = Vec3(u(rng), u(rng), u(rng));
  return c;
}

std::filesystem::path bench_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("sharplines_bench_io_" + std::to_string(::getpid()) + "_" + name);
}

void append(std::string& s, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

std::string text_rows(const PointCloud& c) {
  std::string s;
  s.reserve(c.size() * 60);
  for (const Vec3& p : c.points) {
    append(s, p.x());
    s += ' ';
    append(s, p.y());
    s += ' ';
    append(s, p.z());
    s += '\n';
  }
  return s;
}

void write_text(const std::filesystem::path& path, const std::string& s) {
  std::ofstream f(path, std::ios::binary);
  f.write(s.data(), static_cast<std::streamsize>(s.size()));
}

// Writes the three files once; removed at exit.
struct Files {
  std::filesystem::path binary = bench_file("binary.ply"), ascii = bench_file("ascii.ply"), xyz = bench_file("points.xyz");
  Files() {
    const PointCloud c = random_cloud();
    write_points_ply(binary, c);
    const std::string rows = text_rows(c);
    write_text(ascii, "ply\nformat ascii 1.0\nelement vertex " + std::to_string(kPoints) +
                          "\nproperty double x\nproperty double y\nproperty double z\nend_header\n" + rows);
    write_text(xyz, rows);
  }
  ~Files() {
    std::error_code ec;
    for (const auto& p : {binary, ascii, xyz}) std::filesystem::remove(p, ec);
  }
};

const Files& files() {
  static const Files f;
  return f;
}

void read_bench(benchmark::State& state, const std::filesystem::path& path) {
  std::size_t n = 0;
  for (auto _ : state) {
    const PointCloud c = read_points(path);
    n = c.size();
    benchmark::DoNotOptimize(c.points.data());
  }
  if (n != kPoints) state.SkipWithError("wrong point count");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * std::filesystem::file_size(path)));
}

void BM_ReadBinaryPly1M(benchmark::State& state) { read_bench(state, files().binary); }
void BM_ReadAsciiPly1M(benchmark::State& state) { read_bench(state, files().ascii); }
void BM_ReadXyz1M(benchmark::State& state) { read_bench(state, files().xyz); }

void BM_WriteBinaryPly1M(benchmark::State& state) {
  const PointCloud c = random_cloud();
  const auto path = bench_file("write.ply");
  for (auto _ : state) write_points_ply(path, c);
  std::filesystem::remove(path);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}

}  // namespace

BENCHMARK(BM_ReadBinaryPly1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadAsciiPly1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadXyz1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteBinaryPly1M)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
