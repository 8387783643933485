// Fuzz the mission loader: any bytes must give a Mission or an InputError, never a crash, leak or UB.
#include <cstdint>
#include <string>

#include "dtes/cli/mission.hpp"
#include "dtes/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto doc = dtes::parse_json_text(text, "fuzz.json");
    (void)dtes::cli::parse_mission(std::move(doc), "fuzz.json", "/nonexistent-fuzz-dir");
  } catch (const dtes::InputError&) {
  }
  return 0;
}
