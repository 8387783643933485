#pragma once
// The one integer rule of everything dtes reads as a count, and the one thread rule built on it (issue #23 item 5:
// there were four integer parsers, each with its own idea of a sign, a blank or a leading zero).
#include <cstdint>
#include <optional>
#include <string>

namespace dtes {

// --threads, $DTES_THREADS and `dtes optimize --threads`: an integer in [1, kMaxThreads].
inline constexpr unsigned kMaxThreads = 1024;

// Every seed's bound (a sweep's --seed and /seed, which a merge reads back; a flight band's /seed; the lifetime
// Monte Carlo's /seed): 2^53 - 1, the largest integer N for which N and N + 1 are both exact doubles, so a JSON
// reader that keeps numbers as doubles reads it as itself and reads no other integer as it (2^53 is a double too,
// but so is what 2^53 + 1 rounds to).
inline constexpr std::uint64_t kMaxSeed = 9'007'199'254'740'991ULL;  // 2^53 - 1

namespace io {
// A count: decimal digits only (no sign, no blank, no leading zero, so "01" is not the point 1), at most `max`
// (--samples, --seed, --shard K/N, a sweep CSV's points and header counts). False, `out` untouched, otherwise.
bool parse_count(const std::string& s, std::uint64_t max, std::uint64_t& out);
}  // namespace io

// A thread count by that rule; nullopt otherwise (the caller names the option or variable in its error).
std::optional<unsigned> parse_threads(const std::string& text);

}  // namespace dtes
