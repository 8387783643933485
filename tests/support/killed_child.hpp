#pragma once
// A process stopped by a signal while its outputs are pending (what the signal cleanup is tested on): a forked
// child makes its outputs, says whether it made them, then waits until it is killed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <functional>

namespace dtes::test {

// Forks; the child runs make_outputs, which makes its outputs and, with them still pending (its objects alive),
// calls wait_for_signal(made: every output it meant to make is there), which never returns; the parent kills it
// with `sig` once it has answered. Success: the child made its outputs and died of `sig` (its signal handler's
// cleanup done, the signal re-raised). A make_outputs that returns or throws without waiting counts as not made.
using WaitForSignal = std::function<void(bool made)>;
inline ::testing::AssertionResult killed_after_making(int sig,
                                                     const std::function<void(const WaitForSignal&)>& make_outputs) {
  int ready[2];
  if (::pipe(ready) != 0) return ::testing::AssertionFailure() << "pipe failed";
  const pid_t child = ::fork();
  if (child < 0) return ::testing::AssertionFailure() << "fork failed";
  if (child == 0) {
    const WaitForSignal wait_for_signal = [&](bool made) {
      if (::write(ready[1], made ? "1" : "0", 1) != 1 || !made) ::_exit(3);
      for (;;) ::pause();
    };
    try {
      make_outputs(wait_for_signal);
    } catch (...) {
    }
    (void)!::write(ready[1], "0", 1);
    ::_exit(3);
  }
  char c = 0;
  const bool answered = ::read(ready[0], &c, 1) == 1;
  ::close(ready[0]);
  ::close(ready[1]);
  if (answered) ::kill(child, sig);
  int status = 0;
  if (::waitpid(child, &status, 0) != child) return ::testing::AssertionFailure() << "waitpid failed";
  if (c != '1') return ::testing::AssertionFailure() << "the child did not make its outputs";
  if (!(WIFSIGNALED(status) && WTERMSIG(status) == sig))
    return ::testing::AssertionFailure() << "the child did not die of signal " << sig << " (status " << status << ")";
  return ::testing::AssertionSuccess();
}

}  // namespace dtes::test
