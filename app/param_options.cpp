#include "param_options.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace sharplines::app {

namespace {

std::string read_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the parameter file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read the parameter file");
  return text.str();
}

}  // namespace

void add_param_options(CLI::App* cmd, ParamOptions& o, ParamScope scope) {
  for_each_param(o.given, [&](const ParamSpec& spec, auto& value) {
    if (scope == ParamScope::segment && spec.scope != ParamScope::segment) return;
    using T = std::decay_t<decltype(value)>;
    const std::string option(spec.option), help(spec.help);
    CLI::Option* added = nullptr;
    if constexpr (std::is_same_v<T, bool>) {
      // --border and --no-border; the default is the one without "no".
      added = cmd->add_flag(option + ",!--no-" + option.substr(2), value, help)->capture_default_str();
    } else if constexpr (std::is_same_v<T, SmoothMethod>) {
      const std::string rule(spec.rule);
      added = cmd->add_option_function<std::string>(
                     option,
                     [&value, option, rule](const std::string& word) {
                       if (!smooth_method_from_string(word, value))
                         throw InputError("", option + " must be " + rule + " (got '" + word + "')");
                     },
                     help)
                  ->default_str(to_string(value));
    } else if (spec.key == "step1.alpha_max_deg") {
      // Given, alpha is used as is, noisy cloud or not (imply_given).
      Params& p = o.given;
      added = cmd->add_option_function<double>(option, [&p](double a) { p.step1.alpha_max_deg = a; imply_given(p, "step1.alpha_max_deg"); },
                                             help)
                  ->default_str(CLI::detail::to_string(value));
    } else {
      added = cmd->add_option(option, value, help)->capture_default_str();
    }
    o.options.emplace_back(std::string(spec.key), added);
  });
  if (scope == ParamScope::detect) {
    // The short form of --smooth snap (the default), kept from the first release.
    SmoothMethod& method = o.given.smooth.method;
    CLI::Option* smooth = nullptr;
    for (const auto& [key, option] : o.options)
      if (key == "smooth.method") smooth = option;
    CLI::Option* snap = cmd->add_flag_callback("--snap", [&method] { method = SmoothMethod::snap; },
                                               "Snap line vertices onto the intersection of the fitted faces: --smooth snap, the default");
    snap->excludes(smooth);
    o.options.emplace_back("smooth.method", snap);
  }
  cmd->add_option("--config", o.config,
                  "Parameters from a JSON file: a report of an earlier run (--report) or an object in its "
                  "\"parameters\" keys; options given on the command line win");
}

Params ParamOptions::resolve() const {
  Params params = config.empty() ? Params{} : params_from_json(read_config(config), config);
  // Every option given on the command line over the file's value.
  for_each_param(params, [&](const ParamSpec& spec, auto& value) {
    const bool given_here = std::any_of(options.begin(), options.end(), [&](const auto& entry) {
      return entry.first == spec.key && entry.second->count() > 0;
    });
    if (!given_here) return;
    for_each_param(given, [&](const ParamSpec& from, const auto& given_value) {
      if constexpr (std::is_same_v<std::decay_t<decltype(given_value)>, std::decay_t<decltype(value)>>)
        if (from.key == spec.key) value = given_value;
    });
    if (spec.key == "step1.alpha_max_deg") params.noise.alpha_auto = given.noise.alpha_auto;
  });
  params.validate();
  return params;
}

void warn_large_k(const Params& params, std::size_t points) {
  constexpr std::size_t warn_above = 100;
  const int given = params.step1.k;
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(given, 0)), points > 0 ? points - 1 : 0);
  if (k > warn_above)
    std::fprintf(stderr,
                 "sharplines: warning: --k %d is far beyond what the method needs: the Delaunay 1-ring needs about 20 "
                 "neighbours (the paper's k), and time grows faster than k (15k points: 0.6 s at k = 20, 34 s at 640)\n",
                 given);
}

}  // namespace sharplines::app
