// Reading JSON text (parse_json_text, read_json_file; json_reader.hpp): syntax errors with file:line:column, and
// the nesting, NUL and duplicate-key checks. Split from json_reader.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "json_pointer_token.hpp"

namespace dtes {

using nlohmann::json;

using detail::escape_pointer_token;

namespace {

// 1-based line and column of byte `at` of `text`.
std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t at) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  return {line, col};
}

// A scan of JSON text that the parser has accepted up to the point of interest: where its n-th object key (1-based,
// document order) starts, and where its first number token that overflows a double starts. npos when there is none.
struct JsonScan {
  std::size_t nth_key = 0, key_at = std::string::npos, overflow_at = std::string::npos;
};
JsonScan scan_json(const std::string& text, std::size_t nth_key) {
  JsonScan r;
  r.nth_key = nth_key;
  std::size_t keys = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t start = i;
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      std::size_t j = i + 1;
      while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r')) ++j;
      if (j < text.size() && text[j] == ':' && ++keys == nth_key && r.key_at == std::string::npos) r.key_at = start;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t j = i;
      while (j < text.size() && std::strchr("+-0123456789.eE", text[j]) != nullptr) ++j;
      const std::string token = text.substr(i, j - i);
      if (r.overflow_at == std::string::npos && !std::isfinite(std::strtod(token.c_str(), nullptr))) r.overflow_at = i;
      i = j - 1;
    }
  }
  return r;
}


// Byte offset of the first bracket that opens nesting level kMaxJsonDepth + 1 (strings skipped); npos if none.
std::size_t too_deep_at(const std::string& text) {
  std::size_t depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

// The parser's events as a path: one entry per open container, its current key or element index, and the keys an
// object has had (for duplicates).
struct OpenContainer {
  bool array = false;
  std::size_t index = 0;
  std::string key;
  std::set<std::string> keys;
};

std::string pointer_of(const std::vector<OpenContainer>& open, const std::string& last_key) {
  std::string out;
  for (std::size_t i = 0; i + 1 < open.size(); ++i)
    out += "/" + (open[i].array ? std::to_string(open[i].index) : escape_pointer_token(open[i].key));
  return out + "/" + escape_pointer_token(last_key);
}

}  // namespace

namespace detail {
// For apply_override (json_override.cpp): the same nesting limit on a --set value.
std::size_t json_too_deep_at(const std::string& text) { return too_deep_at(text); }
}  // namespace detail

json parse_json_text(const std::string& text, const std::string& source_name) {
  auto fail_at = [&](std::size_t at, const std::string& what) {
    const auto [line, col] = line_column(text, at);
    throw InputError::at_line(source_name, line, what, col);
  };
  // The parser stops at a NUL byte as at the end of the text: whatever follows would be ignored unseen.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    fail_at(nul, "a NUL byte (JSON text has none: a binary file, or text appended after a NUL?)");
  // A nesting limit, so that no later step (copying, printing, hashing the document: all recursive) can exhaust
  // the stack on a hostile file; a mission is 5 levels deep.
  if (const auto deep = too_deep_at(text); deep != std::string::npos)
    fail_at(deep, fmt::format("nested deeper than {} arrays/objects (a mission is a few levels deep)", kMaxJsonDepth));
  // Duplicate keys are an error: nlohmann (like most readers) silently keeps the last one, so a mission with two
  // "diameter_m" would run with whichever came later. Found through the parser's callback (the open containers
  // give the JSON path), located afterwards by counting keys in the text.
  std::vector<OpenContainer> open;
  std::size_t key_events = 0, duplicate_key_event = 0, nul_key_event = 0;
  std::string duplicate_path, duplicate, nul_path;
  auto element_done = [&] {
    if (!open.empty() && open.back().array) ++open.back().index;
  };
  const json::parser_callback_t on_event = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: open.push_back({false, 0, {}, {}}); break;
      case json::parse_event_t::array_start: open.push_back({true, 0, {}, {}}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!open.empty()) open.pop_back();
        element_done();
        break;
      case json::parse_event_t::key: {
        ++key_events;
        const std::string key = parsed.get<std::string>();
        if (open.empty()) break;
        if (!nul_key_event && key.find('\0') != std::string::npos) {
          nul_key_event = key_events;
          nul_path = pointer_of(open, key);  // written as JSON writes it: a message is a C string
          for (auto at = nul_path.find('\0'); at != std::string::npos; at = nul_path.find('\0', at))
            nul_path.replace(at, 1, "\\u0000");
        }
        if (!duplicate_key_event && !open.back().keys.insert(key).second) {
          duplicate_key_event = key_events;
          duplicate_path = pointer_of(open, key);
          duplicate = key.substr(0, 80);
        }
        open.back().key = key;
        break;
      }
      case json::parse_event_t::value: element_done(); break;
    }
    return true;
  };
  try {
    json doc = json::parse(text, on_event);
    auto fail_at_key = [&](std::size_t event, const std::string& what) {
      const auto at = scan_json(text, event).key_at;
      fail_at(at == std::string::npos ? 0 : at, what);
    };
    if (nul_key_event)
      fail_at_key(nul_key_event, fmt::format("{}: a NUL character (\\u0000) in a key", nul_path));
    if (duplicate_key_event)
      fail_at_key(duplicate_key_event, fmt::format("{}: duplicate key \"{}\" in one object (a JSON reader would "
                                                   "silently keep only one of them)", duplicate_path, duplicate));
    return doc;
  } catch (const json::parse_error& e) {
    // Convert the byte offset into line:column for the message.
    std::size_t line = 1, col = 1;
    std::size_t upto = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < upto; ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    std::string what = e.what();
    auto pos = what.find("error: ");
    if (pos != std::string::npos) what = what.substr(pos + 7);
    throw InputError::at_line(source_name, line, "malformed JSON: " + what, col);
  } catch (const json::exception& e) {
    // e.g. out_of_range for a number that overflows a double (5e1001): the parser gives no position, the text does.
    std::string what = e.what();
    auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    const auto at = scan_json(text, 0).overflow_at;
    if (at != std::string::npos) {
      const auto [line, col] = line_column(text, at);
      throw InputError::at_line(source_name, line, "malformed JSON: " + what, col);
    }
    throw InputError(source_name, "", "malformed JSON: " + what);
  }
}

json read_json_file(const std::string& file) { return parse_json_text(io::read_file(file), file); }

}  // namespace dtes
