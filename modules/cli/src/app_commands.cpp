// The command-line parsers of the CLI's commands (app_options.hpp): each command's options with their help text.
#include <fmt/format.h>

#include <string>

#include "app_options.hpp"
#include "app_text.hpp"
#include "own_parser.hpp"
#include "dtes/cli/init.hpp"
#include "dtes/cli/registry.hpp"

namespace dtes::cli::app {
namespace {
using text::kVarySyntax;

void add_mission(CLI::App& app, Options& o, const char* what = "The mission description (dtes-mission/1 JSON).") {
  app.add_option("MISSION", o.mission, what)->required()->type_name("");
}

// `threads`: the command runs work in parallel (validate computes nothing, so it takes no --threads: one given was
// accepted and did nothing).
void add_common(CLI::App& app, Options& o, bool threads = true) {
  app.add_option("--set", o.sets, "Override a mission field by JSON pointer, validated like the file (repeatable); "
                                  "VALUE null removes the field.")
      ->type_name("PTR=VALUE")->allow_extra_args(false);
  if (threads)
    app.add_option("--threads", o.threads, "Worker threads (default: all cores, or $DTES_THREADS).")->type_name("N");
  app.add_flag("-q,--quiet", o.quiet, "No progress or summary on stderr.");
}

}  // namespace

Command make_command(const std::string& name, Options& o) {
  Command c;
  auto new_app = [&](const std::string& description) {
    c.app = std::make_unique<CLI::App>(description, "dtes " + name);
    c.app->set_help_flag("-h,--help", "Print this command's options and exit.");
    c.app->allow_extras();  // reported after parsing, in the order given
    c.app->get_formatter()->column_width(26);
  };
  if (name == "validate") {
    new_app("Check the mission description as completely as the analyses would, without computing: every error "
            "found (the first of each part: orbit, each body, tether, each section), each naming its JSON path "
            "(exit code 2).");
    add_mission(*c.app, o);
    add_common(*c.app, o, false);
  } else if (name == "report") {
    new_app("The combined report: DIR/NAME.md, .txt, .json and figures/*.svg, for every analysis the mission "
            "describes.");
    add_mission(*c.app, o);
    c.app->add_option("-o,--out", o.out, "Directory of the report (default reports/NAME).")->type_name("DIR");
    c.app->add_option("--only", o.only, "Run only these analyses (comma-separated: " + analysis_names() + ").")
        ->type_name("A,B");
    add_common(*c.app, o);
  } else if (name == "sweep") {
    new_app("Trade study: a grid over any numeric mission fields, each point validated and run through the "
            "analyses, one CSV row per point (on all cores; rows in grid order whatever the thread count).");
    add_mission(*c.app, o, "The mission, or a trade-study file (dtes-sweep/1: mission, vary, set, analyses; sample, "
                                   "samples, seed, design, success for a dispersion).");
    c.app->add_option("--vary", o.varies, "Vary a numeric field over a range or list (repeatable; forms below).")
        ->type_name("PTR=SPEC")->allow_extra_args(false);
    c.app->add_option("--analyses", o.analyses, "Run only these analyses (comma-separated: " + analysis_names() +
                                                    "); stability maps run only when named.")
        ->type_name("A,B");
    c.app->add_option("--columns", o.columns, "Keep only these result columns (comma-separated; a prefix keeps the "
                                              "columns below it: lifetime.severed); the points compute only what they "
                                              "read.")
        ->type_name("C,D");
    c.app->add_option("-o,--out", o.out, "Write the CSV to FILE (default: standard output; missing parent "
                                         "directories are created, as --report's).")
        ->type_name("FILE");
    c.app->add_option("--shard", o.shard, "Run only the points i with i mod N = K - 1 (join shards with dtes merge).")
        ->type_name("K/N");
    c.app->add_option("--sample", o.samples_of, "Disperse a field: PTR=DIST (repeatable; forms below); every grid point "
                                                "gets --samples N samples.")
        ->type_name("PTR=DIST")->allow_extra_args(false);
    c.app->add_option("--samples", o.samples, "Samples per grid point of a dispersion (at least 2: one sample has "
                                                "no spread).")->type_name("N");
    c.app->add_option("--seed", o.seed, "Seed of the dispersion (default 1): sample j is a function of (seed, j).")
        ->type_name("S");
    c.app->add_option("--design", o.design, "mc (plain Monte Carlo, the default) or lhs (Latin hypercube).")
        ->type_name("mc|lhs");
    c.app->add_option("--summary", o.summary, "Where the dispersion's summary JSON goes (default: beside --out, "
                                              "FILE.summary.json; a shard has none: dtes merge writes it).")
        ->type_name("FILE");
    c.app->add_option("--report", o.report_dir, "Also write a trade-study report (figures of the headline results) "
                                                "to DIR (created with its missing parents).")
        ->type_name("DIR");
    detail::decimal(c.app->add_option("--max-hours", o.max_hours, "Refuse a sweep whose first point, timed, says it "
                                                                  "needs longer than H hours on its threads (default "
                                                                  "24; 0: no limit)."))
        ->type_name("H")
        ->check(detail::max_hours_check());
    add_common(*c.app, o);
    c.app->footer(kVarySyntax);
  } else if (name == "init") {
    new_app("Write a starter mission for a kind of design, valid as written (dtes validate passes), and beside it "
            "FILE.notes.txt saying what each value is and why (the mission reader refuses unknown keys, so JSON "
            "\"_comment\" keys are not an option).");
    std::string kinds;
    for (const auto& k : starter_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
    c.app->add_option("--kind", o.kind, "The kind of design: " + kinds + ".")->required()->type_name("KIND");
    c.app->add_option("-o,--out", o.out, "Write the mission to FILE and its notes to FILE's stem + .notes.txt "
                                         "(default: the mission on standard output, the notes on stderr).")
        ->type_name("FILE");
    c.app->add_flag("--force", o.force, "Replace FILE and its notes if they exist (without it, an existing file is "
                                        "an error).");
    c.app->add_flag("-q,--quiet", o.quiet, "No notes or summary.");
  } else if (name == "merge") {
    new_app("Join the CSVs of a sharded sweep into exactly the file a single run writes.");
    c.app->add_option("OUT", o.merge_out, "The merged CSV to write.")->required()->type_name("");
    c.app->add_option("SHARD", o.merge_shards, "The shards' CSVs (any order; every point exactly once).")
        ->required()->type_name("");
    c.app->add_flag("-q,--quiet", o.quiet, "No summary on stdout.");
  } else {
    for (const auto& d : analysis_registry()) {
      if (d.command != name) continue;
      new_app(d.summary + " Prints its report section as text, or JSON with --json.");
      add_mission(*c.app, o);
      c.app->add_flag("--json", o.json,
                      "Print {\"schema\": \"dtes-results/1\", \"mission\": NAME, \"" + d.name + "\": {...}} instead of text.");
      for (const auto& out : d.outputs)
        c.outputs.emplace_back(out.flag, c.app->add_option(out.flag, o.outputs[out.flag], out.help)->type_name(out.value_name));
      add_common(*c.app, o);
    }
  }
  return c;
}

bool is_command(const std::string& name) {
  if (name == "validate" || name == "report" || name == "sweep" || name == "merge" || name == "init") return true;
  for (const auto& d : analysis_registry())
    if (d.command == name) return true;
  return false;
}

}  // namespace dtes::cli::app
