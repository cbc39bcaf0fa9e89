// The one list of parameters (param_table.hpp): what validate(), the report's "parameters"
// and --config (params_from_json) make of it.
#include "sharplines/param_table.hpp"

#include "sharplines/error.hpp"
#include "sharplines/params.hpp"
#include "sharplines/report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <type_traits>

using namespace sharplines;

namespace {

std::string error_of(const Params& p) {
  try {
    p.validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string json_error_of(const std::string& text) {
  try {
    params_from_json(text, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Params, EveryKeyAndOptionIsListedOnceAndTheDefaultsAreValid) {
  std::set<std::string> keys, options;
  std::size_t count = 0;
  const Params defaults;
  for_each_param(defaults, [&](const ParamSpec& spec, const auto&) {
    EXPECT_TRUE(keys.insert(std::string(spec.key)).second) << spec.key;
    EXPECT_TRUE(options.insert(std::string(spec.option)).second) << spec.option;
    EXPECT_EQ(spec.option.substr(0, 2), "--") << spec.option;
    EXPECT_FALSE(spec.help.empty()) << spec.key;
    ++count;
  });
  EXPECT_EQ(count, keys.size());
  EXPECT_NO_THROW(Params{}.validate());
}

TEST(Params, ValidateNamesTheOptionAndTheRule) {
  Params p;
  p.step1.k = 2;
  EXPECT_EQ(error_of(p), "--k must be at least 3 (got 2)");
  p = {};
  p.step1.alpha_max_deg = 90;  // the end is excluded
  EXPECT_EQ(error_of(p), "--alpha must be between 0 and 90 degrees, exclusive (got 90)");
  p = {};
  p.smooth.mu = 0.1;
  EXPECT_EQ(error_of(p), "--taubin-mu must be negative (got 0.1)");
  p = {};
  p.noise.shift_rings = -1;  // automatic: allowed
  p.close.n = 0;
  EXPECT_EQ(error_of(p), "");
  p.noise.support_rings = 0;  // between the automatic -1 and the first ring
  EXPECT_EQ(error_of(p), "--normal-support must be between 1 and 5 rings (-1: automatic) (got 0)");
  p.noise.support_rings = -1;
  p.border.angle_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(p).find("--border-angle must be"), std::string::npos);
}

TEST(Params, EveryParameterIsInTheReportAndAReportFedBackGivesTheSameParameters) {
  Params p;
  p.step1.k = 17;
  p.noise.alpha_auto = false;
  p.border.enabled = false;
  p.close.n = 12;
  p.smooth.method = SmoothMethod::taubin;
  p.smooth.radius = 2.5;
  p.threads = 1;
  Report report;
  report.params = p;
  const nlohmann::json j = nlohmann::json::parse(report.to_json());
  EXPECT_EQ(j["parameters"]["step1"]["k"], 17);
  EXPECT_EQ(j["parameters"]["smooth"]["method"], "taubin");
  EXPECT_EQ(j["parameters"]["threads"], 1);
  const Params back = params_from_json(report.to_json(), "r.json");
  // Every field equal, whatever its type.
  std::size_t compared = 0;
  for_each_param(back, [&](const ParamSpec& spec, const auto& value) {
    for_each_param(p, [&](const ParamSpec& other, const auto& expected) {
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::decay_t<decltype(expected)>>)
        if (other.key == spec.key) {
          EXPECT_TRUE(value == expected) << spec.key;
          ++compared;
        }
    });
  });
  // 35 + outliers.sparse_factor, sparse_region, close.closed_only, sharp.angle_deg + 15 of
  // localise + noise.light_below + sharp.min_met_share + border.fold_share
  EXPECT_EQ(compared, std::size_t{57});
}

TEST(Params, AnObjectOfSomeParametersKeepsTheRestAtTheirDefaults) {
  const Params p = params_from_json(R"({"prune": {"d_max": 7}, "smooth": {"method": "none"}})", "p.json");
  EXPECT_EQ(p.prune.d_max, 7);
  EXPECT_EQ(p.smooth.method, SmoothMethod::none);
  EXPECT_EQ(p.step1.k, Params{}.step1.k);
  EXPECT_EQ(p.smooth.iterations, Params{}.smooth.iterations);
}

TEST(Params, BadJsonIsRefusedWithTheFileAndTheKey) {
  EXPECT_EQ(json_error_of(R"({"step1": {"kk": 20}})"), "p.json: unknown parameter 'step1.kk'");
  EXPECT_EQ(json_error_of(R"({"stepone": {"k": 20}})"), "p.json: unknown parameter 'stepone'");
  EXPECT_EQ(json_error_of(R"({"step1": {"k": 2.5}})"), "p.json: parameter 'step1.k' must be a whole number");
  EXPECT_EQ(json_error_of(R"({"border": {"enabled": 1}})"), "p.json: parameter 'border.enabled' must be true or false");
  EXPECT_EQ(json_error_of(R"({"smooth": {"method": "spline"}})"),
            "p.json: parameter 'smooth.method' must be none, taubin or snap");
  EXPECT_EQ(json_error_of(R"({"step1": {"k": 2}})"), "p.json: parameter 'step1.k' must be at least 3");
  EXPECT_EQ(json_error_of(R"({"step1": {"k": 4294967299}})"), "p.json: parameter 'step1.k' is too large");
  EXPECT_NE(json_error_of(R"({"border": {"angle_deg": 1e400}})").find("p.json: not valid JSON"), std::string::npos);
  EXPECT_EQ(json_error_of("[1, 2]"), "p.json: expected a JSON object of parameters");
  EXPECT_NE(json_error_of("{\"step1\": ").find("p.json: not valid JSON"), std::string::npos);
}
