// Real parts made by other people (data/corpus/parts.tsv, the light CI subset that
// `scripts/corpus.sh --ci` extracts): `sample` then `detect` then `eval`, as a user runs them.
// Thresholds are the measured scores less a margin (measured at the commit that added them:
// figures beside each); a part missing from the corpus folder skips with the command to run.
#include "e2e/cli.hpp"

#include "sharplines/io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace sharplines {
namespace {

using test::run_cli;
using test::slurp;
using test::TempDir;

std::filesystem::path corpus_dir() {
  const char* env = std::getenv("SHARPLINES_CORPUS");
  return env && *env ? std::filesystem::path(env) : std::filesystem::path(SHARPLINES_CORPUS);
}

struct Expected {
  const char* part;
  const char* sample_options;
  double noise;  // the --noise of sample_options, in s
  double min_precision, min_recall;
};

// What ctest -N and a failure print for a parameter: the part and its sample options.
void PrintTo(const Expected& x, std::ostream* os) { *os << x.part << " " << x.sample_options; }

struct Scores {
  double precision = 0, recall = 0, noise = 0;  // noise: measured (report), in s
};

// sample -> detect -> eval --which sharp on one part.
std::optional<Scores> score(const std::string& part, const std::string& sample_options, const TempDir& dir) {
  const std::filesystem::path mesh = corpus_dir() / (part + ".stl");
  const auto s = run_cli("sample '" + mesh.string() + "' -o c.ply --gt gt.obj --seed 1 " + sample_options, dir);
  EXPECT_EQ(s.exit_code, 0) << s.err;
  const auto d = run_cli("detect c.ply -o l.obj --report r.json --quiet", dir);
  EXPECT_EQ(d.exit_code, 0) << d.err;
  const auto e = run_cli("eval l.obj gt.obj --which sharp --json", dir);
  EXPECT_EQ(e.exit_code, 0) << e.err;
  if (s.exit_code != 0 || d.exit_code != 0 || e.exit_code != 0) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  const Curves gt = read_curves(dir / "gt.obj");
  const double noise = nlohmann::json::parse(slurp(dir / "r.json"))["measure"]["noise"].get<double>();
  return Scores{j["precision"].get<double>(), j["recall"].get<double>(), noise / gt.spacing};
}

class Corpus : public ::testing::TestWithParam<Expected> {};

TEST_P(Corpus, SampleDetectEvalScoresAsMeasured) {
  const Expected& x = GetParam();
  if (!std::filesystem::exists(corpus_dir() / (std::string(x.part) + ".stl")))
    GTEST_SKIP() << "the parts corpus is not extracted in " << corpus_dir()
                 << ": run scripts/corpus.sh --ci (or set SHARPLINES_CORPUS)";
  TempDir dir;
  const std::optional<Scores> r = score(x.part, x.sample_options, dir);
  ASSERT_TRUE(r.has_value());
  EXPECT_GE(r->precision, x.min_precision) << x.part << " " << x.sample_options;
  EXPECT_GE(r->recall, x.min_recall) << x.part << " " << x.sample_options;
  // The noise sharplines measures, within 15% of the noise added (0.334 for 0.3 on lever).
  if (x.noise > 0) {
    EXPECT_NEAR(r->noise, x.noise, 0.15 * x.noise) << x.part;
  }
}

// 50,000 points (sample's default; at 30,000 hinge's thin knuckle walls drop to F1 0.65).
// Measured, seeds 1 / 2 / 3: hinge clean P 0.977 / 0.988 / 0.980, R 0.887 / 0.891 / 0.890;
// part1 scanner P 0.959 / 0.950 / 0.984, R 0.916 / 0.911 / 0.898; lever at 0.3 s of noise
// P 0.749 / 0.734 / 0.741, R 0.750 / 0.727 / 0.746. Bounds: the lowest less about 0.06.
INSTANTIATE_TEST_SUITE_P(Parts, Corpus, ::testing::Values(
    Expected{"hinge", "", 0.0, 0.92, 0.83},
    Expected{"part1", "--sampling scanner", 0.0, 0.89, 0.84},
    Expected{"lever", "--noise 0.3", 0.3, 0.67, 0.66}),
    [](const ::testing::TestParamInfo<Expected>& info) { return std::string(info.param.part); });

}  // namespace
}  // namespace sharplines
