#include "dtes/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "dtes/error.hpp"

namespace dtes {

namespace {
std::atomic<bool> quiet_flag{false};
struct OutputChoice {
  std::ostream* out = nullptr;  // nullptr: std::cerr, terminal = isatty(2)
  bool terminal = false;
  double log_interval_s = 10.0;
};
OutputChoice output_choice;
constexpr double kTerminalRedraw_s = 0.2;
}  // namespace

void Progress::set_quiet(bool quiet) { quiet_flag = quiet; }
bool Progress::quiet() { return quiet_flag; }
void Progress::set_output(std::ostream* out, bool terminal, double log_interval_s) {
  output_choice = {out, terminal, log_interval_s};
}
void Progress::reset_output() { output_choice = {}; }

std::string Progress::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const auto s = static_cast<long long>(std::llround(seconds));
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60) : fmt::format("{}:{:02}", s / 60, s % 60);
}

namespace {
bool terminal_output() { return output_choice.out ? output_choice.terminal : isatty(STDERR_FILENO) == 1; }
double interval_s() { return terminal_output() ? kTerminalRedraw_s : output_choice.log_interval_s; }
}  // namespace

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), start_(std::chrono::steady_clock::now()), last_report_(start_) {
  // The first report is due after one interval: short work prints nothing.
  next_report_ns_ = static_cast<long long>(interval_s() * 1e9);
}

Progress::~Progress() {
  if (shown_ && !quiet_flag) report(true);
}

void Progress::advance(std::size_t units) {
  done_.fetch_add(units, std::memory_order_relaxed);
  if (quiet_flag) return;
  const long long now_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_).count();
  long long due = next_report_ns_.load(std::memory_order_relaxed);
  // One thread per interval wins the report; the others go on at once.
  if (now_ns < due || !next_report_ns_.compare_exchange_strong(due, now_ns + static_cast<long long>(interval_s() * 1e9)))
    return;
  report(false);
}

void Progress::report(bool final) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::ostream& out = output_choice.out ? *output_choice.out : std::cerr;
  const std::size_t done = std::min(done_.load(), total_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  // ETA from the mean rate so far (the units of one piece of work are alike: grid points, trials, map rows).
  const double eta = done ? elapsed * (1.0 - fraction) / fraction : std::nan("");
  const std::string times = final ? fmt::format("{} elapsed", format_duration(elapsed))
                                  : fmt::format("{} elapsed, ETA {}", format_duration(elapsed), format_duration(eta));
  if (terminal_output()) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * fraction);
    out << fmt::format("\r{} [{}{}] {}/{} ({:.0f} %) {}\x1b[K", what_, std::string(filled, '#'),
                       std::string(kWidth - filled, ' '), done, total_, 100 * fraction, times)
        << (final ? "\n" : "") << std::flush;
  } else {
    out << fmt::format("{}: {}/{} ({:.0f} %), {}\n", what_, done, total_, 100 * fraction, times) << std::flush;
  }
  shown_ = true;
}

std::string describe_duration(double s) {
  if (!std::isfinite(s)) return "forever";
  if (s >= 86400) return fmt::format("{} d {} h", static_cast<long long>(s / 86400), static_cast<long long>(s / 3600) % 24);
  if (s >= 3600) return fmt::format("{} h {} min", static_cast<long long>(s / 3600), static_cast<long long>(s / 60) % 60);
  if (s >= 60) return fmt::format("{} min {} s", static_cast<long long>(s / 60), static_cast<long long>(s) % 60);
  if (s >= 1) return fmt::format("{:.3g} s", s);
  return fmt::format("{:.3g} ms", s * 1e3);
}

void refuse_beyond_run_time(const std::string& what, double units, double seconds_per_unit, unsigned threads,
                            double limit_s, const std::string& how_to_lift) {
  if (!(limit_s > 0)) return;
  const double total = units * seconds_per_unit / std::max(1u, threads);
  if (!(total > limit_s)) return;
  throw InputError(fmt::format("{}: about {:.4g} × {} over {} thread{} ≈ {}, more than the {} limit; {}", what, units,
                               describe_duration(seconds_per_unit), threads, threads == 1 ? "" : "s",
                               describe_duration(total), describe_duration(limit_s), how_to_lift));
}

}  // namespace dtes
