#pragma once
// One JSON pointer token (RFC 6901 §3: "~" is written "~0", "/" is written "~1"), shared by the reader's paths
// (json_reader.cpp) and the duplicate-key messages of the text parser (json_text.cpp).
#include <string>
#include <string_view>

namespace dtes::detail {

inline std::string escape_pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

}  // namespace dtes::detail
