// --config files: params_from_json on any bytes either gives valid Params or throws
// InputError (never anything else, never a crash).
#include "sharplines/error.hpp"
#include "sharplines/param_table.hpp"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const sharplines::Params p = sharplines::params_from_json(text, "fuzz.json");
    p.validate();  // what it returns is always valid
  } catch (const sharplines::InputError&) {
  }
  return 0;
}
