// A run stopped by a signal leaves the file system as it was: its temporaries, its staging directory and the missing
// parent directories it created for its outputs are gone (deepest first, each only if empty); a directory that was
// there before stays, even an empty one (src/io_cleanup.cpp, src/io_output.cpp).
#include <gtest/gtest.h>


#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "dtes/io.hpp"
#include "killed_child.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
using dtes::test::names_in;
using dtes::test::scratch_dir;

namespace {

// The child makes a report under new/deeper/ (three directories it creates), a CSV under made/ inside the
// pre-existing empty directory `was_empty`, and a CSV straight into the pre-existing `had_files`; then it is killed.
void expect_created_parents_removed_on(int sig, const std::string& name) {
  const auto d = scratch_dir("io_signals_" + name);
  fs::create_directories(d / "was_empty");
  fs::create_directories(d / "had_files");
  dtes::io::write_file_atomic(d / "had_files" / "old.txt", "old\n");
  EXPECT_TRUE(dtes::test::killed_after_making(sig, [&](const dtes::test::WaitForSignal& wait_for_signal) {
    dtes::io::StagedDirectory report(d / "new" / "deeper" / "report");
    dtes::io::write_file_atomic(report.path() / "r.md", "# report\n");
    dtes::io::PendingFile in_empty(d / "was_empty" / "made" / "x.csv", "a\n");
    dtes::io::PendingFile beside(d / "had_files" / "y.csv", "b\n");
    wait_for_signal(fs::is_directory(d / "new" / "deeper") && fs::is_directory(d / "was_empty" / "made"));
  }));
  // new/ (and new/deeper/ in it) were the run's: gone. was_empty/ was there, empty: still there, still empty.
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"had_files", "was_empty"}));
  EXPECT_TRUE(names_in(d / "was_empty").empty());
  EXPECT_EQ(names_in(d / "had_files"), std::vector<std::string>{"old.txt"});
}

}  // namespace

TEST(IoSignals, SigintRemovesTheDirectoriesTheRunCreated) { expect_created_parents_removed_on(SIGINT, "sigint"); }
TEST(IoSignals, SigtermRemovesTheDirectoriesTheRunCreated) { expect_created_parents_removed_on(SIGTERM, "sigterm"); }

// A committed output keeps the directories made for it: a later signal (another output still pending) leaves them.
TEST(IoSignals, ACommittedOutputsDirectoriesStayOnALaterSignal) {
  const auto d = scratch_dir("io_signals_committed");
  EXPECT_TRUE(dtes::test::killed_after_making(SIGTERM, [&](const dtes::test::WaitForSignal& wait_for_signal) {
    dtes::io::PendingFile first(d / "kept" / "deeper" / "a.csv", "a\n");
    first.commit();
    dtes::io::PendingFile second(d / "kept" / "deeper" / "more" / "b.csv", "b\n");
    wait_for_signal(true);
  }));
  EXPECT_EQ(names_in(d / "kept" / "deeper"), std::vector<std::string>{"a.csv"});  // more/ was the second's: gone
}
