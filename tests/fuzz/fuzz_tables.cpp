// Fuzz the table importers (CSV with header; MASTER/ORDEM-style whitespace tables): InputError or a table.
#include <cstdint>
#include <string>

#include "dtes/error.hpp"
#include "dtes/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try { (void)dtes::io::parse_csv_table(text, "fuzz.csv"); } catch (const dtes::InputError&) {}
  try { (void)dtes::io::parse_whitespace_table(text, "fuzz.dat"); } catch (const dtes::InputError&) {}
  return 0;
}
