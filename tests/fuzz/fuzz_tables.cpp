// Fuzz the table importers: generic CSV / MASTER-ORDEM-style whitespace tables, the debris flux-table builders
// (cumulative nodes and per-bin), and the CelesTrak SW-All.csv reader. Each input gives a table or an InputError.
#include <cstdint>
#include <string>

#include "dtes/debris/flux.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/solar_activity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try { (void)dtes::io::parse_csv_table(text, "fuzz.csv"); } catch (const dtes::InputError&) {}
  try {
    auto t = dtes::io::parse_whitespace_table(text, "fuzz.dat");
    if (t.rows.front().size() >= 2) {
      const auto where = [&t](std::size_t i) { return "fuzz.dat:" + std::to_string(t.line_of_row.at(i)); };
      try { (void)dtes::debris::CumulativeFlux::from_nodes(t.column(0), t.column(1), where); } catch (const dtes::InputError&) {}
      try { (void)dtes::debris::CumulativeFlux::from_bins(t.column(0), t.column(1), where); } catch (const dtes::InputError&) {}
    }
  } catch (const dtes::InputError&) {}
  try {
    (void)dtes::lifetime::parse_space_weather(text, "fuzz_sw.csv", "F10.7_OBS_CENTER81", "2000-01-01");
  } catch (const dtes::InputError&) {}
  return 0;
}
