#pragma once
// Error types shared by every module. InputError means the user's input is wrong (CLI exit code 2);
// anything else escaping a module is an internal failure (exit code 1).
#include <stdexcept>
#include <string>

namespace dtes {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where in a text file something went wrong, for messages like "flux.csv:12: expected a number".
[[noreturn]] void throw_file_error(const std::string& file, std::size_t line, const std::string& what);

}  // namespace dtes
