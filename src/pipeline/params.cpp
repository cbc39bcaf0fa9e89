#include "sharplines/params.hpp"

#include "sharplines/error.hpp"
#include "sharplines/param_table.hpp"

#include "pipeline/params_json.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>

namespace sharplines {

namespace {

template <class T>
[[noreturn]] void invalid(std::string_view option, std::string_view rule, T got) {
  std::ostringstream s;
  s << option << " must be " << rule << " (got " << got << ")";
  throw InputError("", s.str());
}

bool in_range(const ParamSpec& spec, double v) {
  if (!std::isfinite(v)) return false;
  if (spec.min_open ? !(v > spec.min) : !(v >= spec.min)) return false;
  return spec.max_open ? v < spec.max : v <= spec.max;
}

// "a.b" -> ("a", "b"); "threads" -> ("", "threads").
std::pair<std::string, std::string> split_key(std::string_view key) {
  const std::size_t dot = key.find('.');
  if (dot == std::string_view::npos) return {"", std::string(key)};
  return {std::string(key.substr(0, dot)), std::string(key.substr(dot + 1))};
}

}  // namespace

const char* to_string(SmoothMethod method) {
  switch (method) {
    case SmoothMethod::none: return "none";
    case SmoothMethod::taubin: return "taubin";
    case SmoothMethod::snap: return "snap";
  }
  return "none";
}

bool smooth_method_from_string(std::string_view name, SmoothMethod& method) {
  for (SmoothMethod m : {SmoothMethod::none, SmoothMethod::taubin, SmoothMethod::snap})
    if (name == to_string(m)) {
      method = m;
      return true;
    }
  return false;
}

void Params::validate() const {
  for_each_param(*this, [](const ParamSpec& spec, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, SmoothMethod>) {
      if (value != SmoothMethod::none && value != SmoothMethod::taubin && value != SmoothMethod::snap)
        invalid(spec.option, spec.rule, static_cast<int>(value));
    } else if constexpr (!std::is_same_v<T, bool>) {
      if (!in_range(spec, static_cast<double>(value))) invalid(spec.option, spec.rule, value);
    }
  });
  if (noise.support_rings == 0) invalid("--normal-support", "between 1 and 5 rings (-1: automatic)", 0);
}

namespace detail {

nlohmann::ordered_json params_to_json(const Params& params) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for_each_param(params, [&](const ParamSpec& spec, const auto& value) {
    const auto [group, field] = split_key(spec.key);
    nlohmann::ordered_json& into = group.empty() ? j : j[group];
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, SmoothMethod>)
      into[field] = to_string(value);
    else
      into[field] = value;
  });
  return j;
}

}  // namespace detail

Params params_from_json(std::string_view text, const std::string& file, Params params) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and number overflow (1e400)
    throw InputError(file, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(file, "expected a JSON object of parameters");
  // A report of an earlier run: its parameters, as they were resolved.
  if (j.contains("parameters") && j["parameters"].is_object()) j = j["parameters"];

  // Every key must be a parameter: a misspelt one would otherwise be ignored without a word.
  std::set<std::string> keys, groups;
  for_each_param(params, [&](const ParamSpec& spec, const auto&) {
    keys.emplace(spec.key);
    if (const auto [group, field] = split_key(spec.key); !group.empty()) groups.insert(group);
  });
  for (const auto& item : j.items()) {
    if (!groups.count(item.key())) {
      if (!keys.count(item.key())) throw InputError(file, "unknown parameter '" + item.key() + "'");
      continue;  // a top-level parameter ("threads"): its type is checked below
    }
    if (!item.value().is_object()) throw InputError(file, "parameter group '" + item.key() + "' must be an object");
    for (const auto& entry : item.value().items())
      if (!keys.count(item.key() + "." + entry.key()))
        throw InputError(file, "unknown parameter '" + item.key() + "." + entry.key() + "'");
  }

  for_each_param(params, [&](const ParamSpec& spec, auto& value) {
    const auto [group, field] = split_key(spec.key);
    const nlohmann::json* node = nullptr;
    if (group.empty()) {
      if (j.contains(field)) node = &j[field];
    } else if (j.contains(group) && j[group].is_object() && j[group].contains(field)) {
      node = &j[group][field];
    }
    if (!node) return;
    using T = std::decay_t<decltype(value)>;
    const std::string where = "parameter '" + std::string(spec.key) + "' ";
    if constexpr (std::is_same_v<T, SmoothMethod>) {
      if (!node->is_string() || !smooth_method_from_string(node->get<std::string>(), value))
        throw InputError(file, where + "must be " + std::string(spec.rule));
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!node->is_boolean()) throw InputError(file, where + "must be true or false");
      value = node->get<bool>();
    } else {
      if (std::is_integral_v<T> && !node->is_number_integer()) throw InputError(file, where + "must be a whole number");
      if (!node->is_number()) throw InputError(file, where + "must be a number");
      // Checked before narrowing: a huge integer would otherwise wrap into range.
      const double v = node->get<double>();
      if (std::is_integral_v<T> && !(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()))
        throw InputError(file, where + "is too large");
      if (!in_range(spec, v)) throw InputError(file, where + "must be " + std::string(spec.rule));
      value = static_cast<T>(std::is_integral_v<T> ? node->get<std::int64_t>() : v);
    }
  });
  try {
    params.validate();
  } catch (const InputError& e) {
    throw InputError(file, e.reason());
  }
  return params;
}

}  // namespace sharplines
