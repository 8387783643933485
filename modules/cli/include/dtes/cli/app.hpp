#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace dtes::cli {
// The whole `dtes` command line; returns the exit code (0 done, 2 bad input or usage, 1 internal failure).
int run_app(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
}  // namespace dtes::cli
