#pragma once
// The commands that carry their own CLI11 parser (dtes density, dtes optimize): one way to parse their arguments.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace dtes::cli::detail {

// CLI11's message in the words of the other errors: extra arguments in the order given (CLI11 lists them
// reversed, as it takes them) and an option given twice said so ("At Most 1 required but received 2").
inline std::string parse_error_text(const CLI::ParseError& e) {
  const std::string m = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const auto colon = m.find(": ");
    std::vector<std::string> extra;
    for (std::size_t at = colon == std::string::npos ? m.size() : colon + 2; at < m.size();) {
      const auto end = std::min(m.find(' ', at), m.size());
      if (end > at) extra.push_back(m.substr(at, end - at));
      at = end + 1;
    }
    std::string list;
    for (auto it = extra.rbegin(); it != extra.rend(); ++it) list += (list.empty() ? "" : " ") + *it;
    if (!list.empty()) return "not an argument this command takes: " + list;
  }
  if (const auto at = m.find("At Most 1 required but received"); at != std::string::npos)
    return m.substr(0, at) + "given more than once (it takes one value)";
  return m;
}

// Parses args (args[0] is the command's name) with `app`. Returns the exit code to return at once — 0 after printing
// --help, 2 after a parse error with a pointer to the command's --help — or nullopt when the command should run.
inline std::optional<int> parse_own_command(CLI::App& app, const std::vector<std::string>& args, std::ostream& out,
                                            std::ostream& err) {
  try {
    std::vector<std::string> rest(args.rbegin(), args.rend() - 1);  // CLI11 takes them reversed, without the name
    app.parse(rest);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    err << fmt::format("dtes {0}: {1}\n(run dtes {0} --help for its options)\n", args.front(), parse_error_text(e));
    return 2;
  }
  return std::nullopt;
}

}  // namespace dtes::cli::detail
