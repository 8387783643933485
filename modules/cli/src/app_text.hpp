#pragma once
// The CLI's help texts (usage, the --vary/--sample syntax, the materials table), kept apart from app.cpp's parsing.
#include <fmt/format.h>

#include <string>

#include "dtes/cli/registry.hpp"
#include "dtes/materials.hpp"

namespace dtes::cli::text {

// `dtes --help`. The analysis commands' lines and the analyses' names are the registry's (AnalysisDescriptor::usage).
inline constexpr const char* kUsageHead = R"(dtes — mission analysis for small tethered satellites (AAS 97-406 and beyond)

usage: dtes <command> MISSION.json [options]      (dtes <command> --help: that command's options)

commands:
  validate  MISSION.json                      check the mission description only
)";
inline constexpr const char* kUsageCommands = R"(  report    MISSION.json [--out DIR] [--only A,B]  combined report: DIR/NAME.md, .txt, .json, figures/*.svg
  sweep     MISSION.json --vary PTR=FROM:TO:N [--vary ...] [--analyses A,B] [--out FILE.csv]
            [--shard K/N] [--report DIR]      trade study over any numeric fields, CSV out, all cores
            [--sample PTR=DIST --samples N]   dispersion: N samples of uncertain fields, FILE.summary.json
            (or TRADE.json: a dtes-sweep/1 file naming the mission, its axes and analyses)
  merge     OUT.csv SHARD1.csv SHARD2.csv ... join sharded sweep CSVs into the single-run file
  init      --kind KIND [--out FILE]          a starter mission (cubesat-pair, paper-baseline) and its notes
  density   --model KIND --points P.csv [--space-weather FILE] [--out F.csv]  an atmosphere at points
            (nrlmsise00, activity_table --level L, vallado, harris_priester, f107, exponential): CSV out
  optimize  OPT.json [--out DIR]              design optimization (dtes-optimize/1): NLopt (one objective) or
            pagmo2 NSGA-II (two); best.json, evaluations.csv, optimization.json and a report in DIR
  help schema PTR                             a key as the parsers read it: unit, type and bounds, default, meaning
            (--markdown PTR: its table; --json-schema mission|sweep|optimize: the JSON Schema)
  help materials                              the /tether/material table: E, density, strength, damping, sources

common options (the mission commands validate … report and sweep; the others take what they list):
  --set PTR=VALUE   override a mission field by JSON pointer (repeatable), validated like the file (density's
                    --set KEY=VALUE is a key of its atmosphere)
  --threads N       worker threads (default: all cores, or $DTES_THREADS); also optimize
  --quiet           no progress or summary on stderr; also merge, init and optimize
  --help            the command's options; dtes --version
outputs (--out, --csv, --report, --summary, --flux-out, merge's OUT): missing parent directories are created, and
                    removed again when the command fails; a file or report lands whole or not at all

)";
inline constexpr const char* kUsageTail = R"(exit codes: 0 done, 2 bad input or usage (the message names the field or file:line), 3 I/O failure (disk full,
            device error: nothing half-written is left), 1 internal failure
)";

inline std::string usage() {
  std::string out = kUsageHead;
  for (const auto& d : analysis_registry()) out += fmt::format("  {:<9} MISSION.json {}\n", d.command, d.usage);
  out += kUsageCommands;
  out += "analyses: " + analysis_names(", ") + "\n";
  return out + kUsageTail;
}

inline constexpr const char* kVarySyntax = R"(--vary forms (repeatable; the grid is the cartesian product, the first axis varying slowest):
  PTR=FROM:TO:N       N points, linearly spaced from FROM to TO
  PTR=log:FROM:TO:N   N points, geometrically spaced (FROM, TO > 0)
  PTR=[a,b,c]         the listed values (also PTR=a,b,c)
PTR is a JSON pointer into the mission, e.g. /tether/diameter_m=1e-4:5e-4:5.

--sample forms (a dispersion: --samples N samples of these inputs at every grid point; --vary optional):
  PTR=normal:MU:SIGMA           PTR=lognormal:MEDIAN:FACTOR (FACTOR: geometric standard deviation)
  PTR=uniform:A:B               PTR=triangular:A:MODE:B               PTR=choice:[a,b,c] (equally likely)
The summary (mean, sd, 5/50/95 % quantiles and their error, Spearman sensitivities, success probabilities with
Wilson intervals) goes to FILE.summary.json beside --out FILE.csv; success criteria come from a trade file's
"success" object (defaults: stable deployment, tension margin >= 2, the mission's survival target, compliance).)";

inline std::string materials_help() {
  std::string out = "/tether/material: each fills E, density, breaking stress and loss factor unless the mission "
                    "gives them (field by field); the loss factor eta sets the damping c = eta E / omega_1(l)\n";
  auto value = [](const MaterialValue& v, double scale, const char* unit) {
    return v.value ? fmt::format("{:g} {}", *v.value / scale, unit) : std::string("(none)");
  };
  for (const auto& m : materials()) {
    out += fmt::format("\n{} ({})\n", m.key, m.name);
    out += fmt::format("  youngs_modulus_Pa   {:<18} {}\n", value(m.youngs_modulus_Pa, 1e9, "GPa"), m.youngs_modulus_Pa.source);
    out += fmt::format("  density_kg_m3       {:<18} {}\n", value(m.density_kg_m3, 1, "kg/m3"), m.density_kg_m3.source);
    out += fmt::format("  breaking_stress_Pa  {:<18} {}\n", value(m.breaking_stress_Pa, 1e9, "GPa"), m.breaking_stress_Pa.source);
    out += fmt::format("  loss_factor         {:<18} {}\n", value(m.loss_factor, 1, ""), m.loss_factor.source);
  }
  return out;
}

}  // namespace dtes::cli::text
