#pragma once
// Test scratch space: a fresh, empty directory per test (named for the test and the process, so parallel ctest
// runs never share one) and a directory's entries as a sorted list (what a test of written outputs compares).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace dtes::test {

// <tmp>/dtes_<name>_<pid>, emptied if a previous run left it.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("dtes_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The names in `dir`, sorted, hidden ones included.
inline std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace dtes::test
