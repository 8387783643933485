#pragma once
// How an analysis runs, as opposed to what it computes: passed explicitly from the caller (the CLI's --threads and
// --quiet) to each analysis instead of through environment variables or process-wide switches (issue #10). Results
// never depend on it. A default-constructed context is what a library user gets: every core (dtes::default_threads(),
// which honours $DTES_THREADS) and progress on stderr.
#include "dtes/parallel.hpp"

namespace dtes {

struct RunContext {
  unsigned threads = 0;  // workers of the parallel loops; 0: dtes::default_threads()
  bool quiet = false;    // no progress or summary on stderr
  // Work whose first piece, timed, says the whole would take longer is refused before the rest runs
  // (dtes::refuse_beyond_run_time; the CLI's --max-hours, default a day); <= 0: no limit. Used by optimize.
  double run_limit_s = 24 * 3600.0;
  // The worker count the parallel loops use under this context.
  unsigned worker_threads() const { return threads ? threads : default_threads(); }
};

}  // namespace dtes
