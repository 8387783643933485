// The two wordings of a user's inputs (input_wording.hpp): the command line's options, the Python module's arguments.
#include "dtes/input_wording.hpp"

#include <fmt/format.h>

#include <atomic>

#include "dtes/error.hpp"

namespace dtes::wording {

namespace {
std::atomic<bool> python_caller{false};  // set once at import; atomic because worker threads build messages too

const char* argument_of(Input in) {
  switch (in) {
    case Input::set: return "set";
    case Input::vary: return "vary";
    case Input::sample: return "sample";
  }
  return "";
}
// The option is the argument's name behind "--": one table for both wordings.
std::string option_of(Input in) { return std::string("--") + argument_of(in); }

// A set value as Python wrote it: the JSON literals null, true, false are None, True, False there.
std::string python_value(std::string_view json) {
  if (json == "null") return "None";
  if (json == "true") return "True";
  if (json == "false") return "False";
  return std::string(json);
}
}  // namespace

void set_caller(Caller c) { python_caller = c == Caller::python; }
bool python() { return python_caller; }

std::string pick(std::string_view command_line, std::string_view python_words) {
  return std::string(python() ? python_words : command_line);
}

std::string name(Input in) { return python() ? std::string(argument_of(in)) : option_of(in); }

std::string field(Input in, std::string_view pointer) {
  return python() ? fmt::format("{}[\"{}\"]", argument_of(in), pointer) : fmt::format("{} {}", option_of(in), pointer);
}

std::string entry(Input in, std::string_view assignment) {
  if (!python()) return fmt::format("{} {}", option_of(in), assignment);
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) return field(in, assignment);
  const std::string_view value = assignment.substr(eq + 1);
  const std::string key = field(in, assignment.substr(0, eq));
  if (in == Input::set) return fmt::format("{} = {}", key, python_value(value));
  if (in == Input::vary && !value.empty() && value.front() == '[') return key;  // a list: its key says which
  return fmt::format("{} = \"{}\"", key, value);
}

std::string column(std::size_t i, std::string_view name) {
  return python() ? fmt::format("columns[{}] \"{}\"", i, name) : fmt::format("--columns {}", name);
}

std::string in_file_entry(const InputError& e) { return python() ? e.message() : e.what(); }

}  // namespace dtes::wording
