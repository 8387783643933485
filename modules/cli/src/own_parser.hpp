#pragma once
// The commands that carry their own CLI11 parser (dtes density, dtes optimize): one way to parse their arguments.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace dtes::cli::detail {

// CLI11's message in the words of the other errors: an option given twice is said so ("At Most 1 required but
// received 2").
inline std::string parse_error_text(const CLI::ParseError& e) {
  const std::string m = e.what();
  if (const auto at = m.find("At Most 1 required but received"); at != std::string::npos)
    return m.substr(0, at) + "given more than once (it takes one value)";
  return m;
}

// Arguments a command does not take, named in the order given (CLI11's own message lists them reversed): the
// parser allows extras and the caller reports what remains.
inline std::optional<int> refuse_extras(const CLI::App& app, const std::string& command, std::ostream& err) {
  const auto extra = app.remaining();
  if (extra.empty()) return std::nullopt;
  std::string list;
  for (const auto& a : extra) list += (list.empty() ? "" : " ") + a;
  err << fmt::format("dtes {}: not an argument this command takes: {}\n(run dtes {} --help for its options)\n",
                     command, list, command);
  return 2;
}

// A number option (--max-hours, density's --reference-altitude-km ...) decimal, as every number dtes reads (the
// tables' io::parse_number, JSON, --vary): CLI11 converts with strtold, which reads hexadecimal too (0x1p9 was 512).
// Refused in the words CLI11 refuses any other text that is not a number with ("Could not convert: --max-hours =
// 0x1p3"). NaN and infinity are left to the option's own range check, which names them.
inline CLI::Option* decimal(CLI::Option* option) {
  const std::string name = option->get_name();
  option->check(CLI::Validator(
      [name](std::string& v) {
        if (v.find_first_of("xX") != std::string::npos) throw CLI::ConversionError(name, std::vector<std::string>{v});
        return std::string();
      },
      ""));
  return option;
}

// --max-hours H (dtes sweep, dtes optimize): a finite number of hours in [0, 10⁶]. CLI::Range lets NaN through
// (every comparison with it is false).
inline CLI::Validator max_hours_check() {
  return CLI::Validator(
      [](std::string& v) {
        const double h = std::strtod(v.c_str(), nullptr);  // not a number: CLI11's conversion says so
        return std::isfinite(h) && h >= 0 && h <= 1e6 ? std::string()
                                                      : "expected a number of hours in [0, 1000000], got " + v;
      },
      "in [0, 1e6]");
}

// Parses args (args[0] is the command's name) with `app`. Returns the exit code to return at once — 0 after printing
// --help, 2 after a parse error with a pointer to the command's --help — or nullopt when the command should run.
inline std::optional<int> parse_own_command(CLI::App& app, const std::vector<std::string>& args, std::ostream& out,
                                            std::ostream& err) {
  try {
    std::vector<std::string> rest(args.rbegin(), args.rend() - 1);  // CLI11 takes them reversed, without the name
    app.allow_extras();
    app.parse(rest);
    if (auto refused = refuse_extras(app, args.front(), err)) return refused;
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
