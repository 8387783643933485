#pragma once
// Shared test helpers.
#include <functional>
#include <string>

#include "dtes/error.hpp"

namespace dtes::test {
// The message of the InputError that f throws, or "(no error)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace dtes::test
