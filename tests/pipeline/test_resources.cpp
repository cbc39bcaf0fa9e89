// The memory check's estimate and refusal (resources.hpp). The estimate against measured
// peaks is scripts/memory_check.sh's job (docs/MEMORY.md), not a test's: these pin how the
// estimate follows the run's options and what the refusal says.
#include "sharplines/error.hpp"
#include "sharplines/resources.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace {

using sharplines::check_memory;
using sharplines::estimate_run_memory;
using sharplines::InputError;
using sharplines::MemoryEstimate;
using sharplines::NoisePath;
using sharplines::Params;
using sharplines::RunShape;

constexpr std::uint64_t kMillion = 1'000'000;

// The refusal's reason for these arguments, or "" when the run fits.
std::string refusal(std::uint64_t points, const Params& params, const RunShape& shape, std::uint64_t available,
                    std::uint64_t held = 0) {
  try {
    check_memory("a.ply", points, params, shape, available, held);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "a.ply");
    return e.reason();
  }
  return "";
}

TEST(Resources, EstimateFollowsTheStagesTheRunHas) {
  const Params params;
  const std::uint64_t clean = estimate_run_memory(10 * kMillion, params, {}, NoisePath::clean).bytes;
  const MemoryEstimate noisy = estimate_run_memory(10 * kMillion, params, {}, NoisePath::noisy);
  EXPECT_GT(noisy.bytes, clean);
  EXPECT_STREQ(noisy.stage, "noise filtering");
  // Before the noise is measured the check takes the larger; a cloud never filtered, the clean.
  EXPECT_EQ(estimate_run_memory(10 * kMillion, params, {}).bytes, noisy.bytes);
  Params never = params;
  never.noise.threshold = -1;
  EXPECT_EQ(estimate_run_memory(10 * kMillion, never, {}).bytes, clean);
  // Options only add their stage; the largest stage is the peak.
  const RunShape labels{.labels = true}, render{.render = true};
  EXPECT_GE(estimate_run_memory(10 * kMillion, never, labels).bytes, clean);
  EXPECT_GT(estimate_run_memory(10 * kMillion, never, render).bytes, clean);
  EXPECT_STREQ(estimate_run_memory(10 * kMillion, never, render).stage, "--render");
  // A file much larger than its points (a text file with long lines) peaks while being read.
  const MemoryEstimate reading = estimate_run_memory(kMillion, params, {.file_bytes = 10'000 * kMillion});
  EXPECT_STREQ(reading.stage, "reading");
  EXPECT_GT(reading.bytes, 10'000 * kMillion);
  // k does not enter (the peaks at k = 10, 20, 40 are within 3%: docs/MEMORY.md).
  Params k40 = params;
  k40.step1.k = 40;
  EXPECT_EQ(estimate_run_memory(10 * kMillion, k40, {}).bytes, estimate_run_memory(10 * kMillion, params, {}).bytes);
  // Linear in the points, and saturating instead of wrapping round.
  const std::uint64_t one = estimate_run_memory(kMillion, params, {}).bytes;
  const std::uint64_t ten = estimate_run_memory(10 * kMillion, params, {}).bytes;
  EXPECT_EQ(estimate_run_memory(19 * kMillion, params, {}).bytes - ten, ten - one);
  EXPECT_EQ(estimate_run_memory(UINT64_MAX / 2, params, {}).bytes, UINT64_MAX);
  EXPECT_EQ(sharplines::estimate_pipeline_bytes(10 * kMillion, params), ten);
}

TEST(Resources, FitsExactlyUpToAvailablePlusHeld) {
  const Params params;
  const RunShape shape{.labels = true};
  const std::uint64_t need = estimate_run_memory(kMillion, params, shape).bytes;
  EXPECT_EQ(refusal(kMillion, params, shape, need), "");
  EXPECT_EQ(refusal(kMillion, params, shape, need - 1000, 1000), "");  // the cloud already read counts
  EXPECT_NE(refusal(kMillion, params, shape, need - 1), "");
  EXPECT_NO_THROW(check_memory("a.ply", kMillion, params, shape, std::nullopt, 0));  // unknown: no check
}

TEST(Resources, RefusalSaysByHowMuchAndWhatWouldFit) {
  const Params params;
  const RunShape shape{.labels = true, .render = true};
  const std::uint64_t points = 100 * kMillion;
  Params clean_params = params;
  clean_params.noise.threshold = -1;
  // Room for the clean run without the options, not for the noisy one or any option.
  const std::uint64_t room = estimate_run_memory(points, clean_params, {}).bytes;
  const std::string why = refusal(points, params, shape, room);
  EXPECT_NE(why.find("100,000,000 points need about"), std::string::npos) << why;
  EXPECT_NE(why.find("(writing the labelled points)"), std::string::npos) << why;  // the stage of the peak (233 B/pt, --render 216)
  EXPECT_NE(why.find(" more than the "), std::string::npos) << why;
  EXPECT_NE(why.find("--force"), std::string::npos) << why;
  EXPECT_EQ(why.find("without --labels ("), std::string::npos) << why;  // does not fit either
  EXPECT_EQ(why.find("without --render ("), std::string::npos) << why;
  EXPECT_EQ(why.find("without --labels and --render"), std::string::npos) << why;  // noisy still
  // The subsampled size named does fit, and is the most that does rounded down to 2 digits.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(why, m, std::regex("subsampled to at most ([0-9,]+) points"))) << why;
  const std::uint64_t most = std::stoull(std::regex_replace(m[1].str(), std::regex(","), ""));
  EXPECT_LE(estimate_run_memory(most, params, shape).bytes, room);
  EXPECT_GT(estimate_run_memory(most * 11 / 10 + 1, params, shape).bytes, room);
  // Without the options, only the noise filtering is too much: the message offers to skip it.
  const std::string noisy = refusal(points, params, {}, room);
  EXPECT_NE(noisy.find("(noise filtering)"), std::string::npos) << noisy;
  EXPECT_NE(noisy.find("--noise-threshold -1"), std::string::npos) << noisy;
  // Nothing fits: said so, still one line.
  const std::string none = refusal(points, params, shape, 1);
  EXPECT_NE(none.find("nothing smaller fits"), std::string::npos) << none;
  EXPECT_EQ(none.find('\n'), std::string::npos);
}

TEST(Resources, ThisMachineSaysWhatItHas) {
  ASSERT_TRUE(sharplines::available_memory_bytes().has_value());
  EXPECT_GT(*sharplines::available_memory_bytes(), 0u);
  ASSERT_TRUE(sharplines::resident_bytes().has_value());
  EXPECT_GT(*sharplines::resident_bytes(), 0u);
  ASSERT_TRUE(sharplines::address_space_bytes().has_value());
  EXPECT_GE(*sharplines::address_space_bytes(), *sharplines::resident_bytes());
}

}  // namespace
