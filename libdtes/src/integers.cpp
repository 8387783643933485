#include "dtes/integers.hpp"

#include <cerrno>
#include <cstdlib>

namespace dtes {

bool io::parse_count(const std::string& s, std::uint64_t max, std::uint64_t& out) {
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  if (s.size() > 1 && s[0] == '0') return false;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE || v > max) return false;
  out = v;
  return true;
}

std::optional<unsigned> parse_threads(const std::string& text) {
  std::uint64_t n = 0;
  if (!io::parse_count(text, kMaxThreads, n) || n < 1) return std::nullopt;
  return static_cast<unsigned>(n);
}

}  // namespace dtes
