#pragma once
// Progress of long work (sweeps, stability maps, Monte Carlo, bead runs; issue #15) on stderr:
//   dtes::Progress p("beads", total);  ...  p.advance();   (or p.advance(k): k more units done)
// On a terminal (isatty(2)) a bar with the count, elapsed time and ETA, redrawn at most every 0.2 s; on anything else
// (a batch log) one line every ~10 s, so a log shows the job is alive without filling up. Silent under
// Progress::set_quiet(true) (the CLI's --quiet) and for work that ends before the first report would be due.
// advance() may be called from any thread (the parallel loops); it costs one atomic add between reports.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <mutex>
#include <string>

namespace dtes {

// The one rule for work too long to start (issue #28 item 7), shared by every loop that can run for hours (a
// sweep's points, the lifetime module's Monte Carlo cases, compliance draws, length tables): `units` of work at
// `seconds_per_unit` each (measured on this machine or modelled), spread over `threads`, against `limit_s`.
// Refused before any work, with the estimate and how to lift the limit, as an InputError:
//   "<what>: about <units> × <per unit> over <threads> threads ≈ <total>, more than the <limit> limit; <how_to_lift>"
// Nothing happens when limit_s <= 0 (no limit) or the estimate is within it.
inline constexpr double kDefaultRunLimit_s = 24 * 3600.0;  // a day: beyond it, split the work or say so
void refuse_beyond_run_time(const std::string& what, double units, double seconds_per_unit, unsigned threads,
                            double limit_s, const std::string& how_to_lift);
// "3 d 4 h", "5 h 12 min", "4 min 10 s", "2.5 s", "12 ms": a duration for such a message.
std::string describe_duration(double seconds);

class Progress {
 public:
  // `what` names the work in the line ("sweep", "stability map"); `total` units of it.
  Progress(std::string what, std::size_t total);
  ~Progress();  // finishes the bar (a final line) if anything was shown
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::size_t units = 1);
  std::size_t done() const { return done_.load(std::memory_order_relaxed); }

  static void set_quiet(bool quiet);  // process-wide (the CLI sets it from --quiet)
  static bool quiet();
  // Where reports go and how (tests; default std::cerr, a terminal when isatty(2)): `terminal` false gives the
  // batch-log lines, one every `log_interval_s`.
  static void set_output(std::ostream* out, bool terminal, double log_interval_s = 10.0);
  static void reset_output();

  // "12:34" / "1:02:03" for the elapsed and remaining times.
  static std::string format_duration(double seconds);

 private:
  void report(bool final);
  std::string what_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_, last_report_;
  std::atomic<long long> next_report_ns_{0};  // since start_: the earliest time of the next report
  std::mutex mutex_;
  bool shown_ = false;
};

}  // namespace dtes
