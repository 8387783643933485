// Outputs never destroy what they land on (issue #14): devices and FIFOs are written, links kept, directories and
// empty names refused, a full disk reported as IoError with the system's reason, temporary files in $TMPDIR and
// removed on SIGINT/SIGTERM, a report directory swapped in whole.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "killed_child.hpp"
#include "scratch_dir.hpp"
#include "dtes/io_error.hpp"

namespace fs = std::filesystem;
using dtes::test::names_in;
using dtes::test::scratch_dir;
using dtes::io::read_file;
using dtes::io::write_file_atomic;

namespace {

template <class E>
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error of the expected type)";
}

// Sets an environment variable for one scope.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(std::string n, const std::string& value) : name(std::move(n)) {
    if (const char* v = std::getenv(name.c_str())) old = v;
    ::setenv(name.c_str(), value.c_str(), 1);
  }
  ~ScopedEnv() { old ? ::setenv(name.c_str(), old->c_str(), 1) : ::unsetenv(name.c_str()); }
};

}  // namespace

TEST(IoOutput, RegularFileIsReplacedKeepingItsPermissionsAndNoTemporaryIsLeft) {
  const auto d = scratch_dir("io_regular");
  write_file_atomic(d / "a.csv", "old\n");
  fs::permissions(d / "a.csv", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_file_atomic(d / "a.csv", "new\n");
  EXPECT_EQ(read_file(d / "a.csv"), "new\n");
  EXPECT_EQ(fs::status(d / "a.csv").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(names_in(d), std::vector<std::string>{"a.csv"});
}

TEST(IoOutput, DevNullIsWrittenAndStaysADevice) {
  EXPECT_NO_THROW(write_file_atomic("/dev/null", "x"));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(IoOutput, DevFullIsAnIoErrorWithTheSystemsReason) {
  const std::string msg = message_of<dtes::IoError>([] { write_file_atomic("/dev/full", "x"); });
  EXPECT_NE(msg.find("/dev/full"), std::string::npos) << msg;
  EXPECT_NE(msg.find("No space left on device"), std::string::npos) << msg;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(IoOutput, FifoIsWrittenNotReplaced) {
  const auto d = scratch_dir("io_fifo");
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    received.assign(std::istreambuf_iterator<char>(in), {});
  });
  write_file_atomic(fifo, "through the pipe\n");
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_EQ(names_in(d), std::vector<std::string>{"pipe"});
}

TEST(IoOutput, ProcSelfFdReachesTheOpenFile) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  write_file_atomic("/proc/self/fd/" + std::to_string(p[1]), "to the pipe");
  ::close(p[1]);
  char buf[64];
  const ssize_t n = ::read(p[0], buf, sizeof buf);
  ::close(p[0]);
  EXPECT_EQ(std::string(buf, n > 0 ? n : 0), "to the pipe");

  // A regular file behind the descriptor (as after `dtes ... --out /dev/stdout > file`): same file, appended to.
  const auto d = scratch_dir("io_procfd");
  const int fd = ::open((d / "out.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "head\n", 5), 5);
  struct stat before {}, after {};
  ::fstat(fd, &before);
  write_file_atomic("/proc/self/fd/" + std::to_string(fd), "body\n");
  ::fstat(fd, &after);
  ::close(fd);
  EXPECT_EQ(before.st_ino, after.st_ino);
  EXPECT_EQ(read_file(d / "out.txt"), "head\nbody\n");
  EXPECT_EQ(::stat((d / "out.txt").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);  // not replaced by a new inode
}

TEST(IoOutput, SymlinkIsKeptAndItsTargetReplaced) {
  const auto d = scratch_dir("io_symlink");
  fs::create_directories(d / "runs");
  write_file_atomic(d / "runs" / "run1.csv", "old\n");
  fs::create_symlink("runs/run1.csv", d / "latest.csv");  // relative, resolved against the link's directory
  fs::create_symlink("latest.csv", d / "current.csv");    // a chain of two
  write_file_atomic(d / "current.csv", "new\n");
  EXPECT_TRUE(fs::is_symlink(d / "current.csv"));
  EXPECT_TRUE(fs::is_symlink(d / "latest.csv"));
  EXPECT_EQ(read_file(d / "runs" / "run1.csv"), "new\n");
  EXPECT_EQ(names_in(d / "runs"), std::vector<std::string>{"run1.csv"});

  fs::create_symlink("runs/run2.csv", d / "dangling.csv");  // a dangling link: its target is created
  write_file_atomic(d / "dangling.csv", "fresh\n");
  EXPECT_TRUE(fs::is_symlink(d / "dangling.csv"));
  EXPECT_EQ(read_file(d / "runs" / "run2.csv"), "fresh\n");
}

TEST(IoOutput, DirectoryIsRefusedSayingSoAndLeftUntouched) {
  const auto d = scratch_dir("io_dir_target");
  write_file_atomic(d / "keep.txt", "x");
  const std::string msg = message_of<dtes::InputError>([&] { write_file_atomic(d, "content"); });
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("Success"), std::string::npos) << msg;
  EXPECT_EQ(names_in(d), std::vector<std::string>{"keep.txt"});
  const std::string slash = message_of<dtes::InputError>([&] { write_file_atomic(d / "new/", "content"); });
  EXPECT_NE(slash.find("expected a file name"), std::string::npos) << slash;
}

TEST(IoOutput, EmptyNameIsRefused) {
  const std::string msg = message_of<dtes::InputError>([] { write_file_atomic("", "content"); });
  EXPECT_NE(msg.find("empty"), std::string::npos) << msg;
}

TEST(IoOutput, AParentThatCannotBeADirectoryIsAnInputErrorWithTheSystemsReason) {
  const auto d = scratch_dir("io_parent_is_a_file");
  write_file_atomic(d / "notes.txt", "a file, not a directory\n");
  const std::string msg = message_of<dtes::InputError>([&] { write_file_atomic(d / "notes.txt" / "x" / "y.txt", "x"); });
  EXPECT_NE(msg.find((d / "notes.txt" / "x" / "y.txt").string() + ": cannot write: Not a directory"), std::string::npos)
      << msg;
  EXPECT_THROW(dtes::io::create_directories("/proc/dtes-cannot-create"), dtes::InputError);
}

// A file's missing parents are created as a report directory's are, and go again with a file never committed.
TEST(IoOutput, AFileCreatesItsMissingParentsAndRemovesThemUncommitted) {
  const auto d = scratch_dir("io_file_parents");
  write_file_atomic(d / "a" / "b" / "x.csv", "1\n");
  EXPECT_EQ(read_file(d / "a" / "b" / "x.csv"), "1\n");
  {
    dtes::io::PendingFile never(d / "new" / "deeper" / "y.csv", "2\n");
    EXPECT_TRUE(fs::is_directory(d / "new" / "deeper"));
  }
  EXPECT_EQ(names_in(d), std::vector<std::string>{"a"});
  {  // content that cannot be made: the constructor throws, and the parents it made go with it
    auto refuse = [](const dtes::io::PendingFile::ChunkWriter&) { throw dtes::InputError("refused while streaming"); };
    EXPECT_THROW(dtes::io::PendingFile(d / "c" / "z.csv", refuse), dtes::InputError);
  }
  EXPECT_EQ(names_in(d), std::vector<std::string>{"a"});
  {  // an existing (empty) parent is never removed
    fs::create_directories(d / "kept");
    dtes::io::PendingFile never(d / "kept" / "sub" / "w.csv", "3\n");
  }
  EXPECT_EQ(names_in(d / "kept"), std::vector<std::string>{});
  EXPECT_TRUE(fs::is_directory(d / "kept"));
}

TEST(IoOutput, PendingFileTouchesNothingUntilCommitted) {
  const auto d = scratch_dir("io_pending");
  write_file_atomic(d / "a.csv", "old\n");
  {
    dtes::io::PendingFile f(d / "a.csv", "new\n");
    EXPECT_EQ(read_file(d / "a.csv"), "old\n");
    EXPECT_EQ(names_in(d).size(), 2u);  // a.csv and its temporary
  }
  EXPECT_EQ(read_file(d / "a.csv"), "old\n");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"a.csv"});
  dtes::io::PendingFile f(d / "a.csv", "new\n");
  f.commit();
  EXPECT_EQ(read_file(d / "a.csv"), "new\n");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"a.csv"});
}

TEST(IoOutput, TemporaryFileGoesToTmpdir) {
  const auto d = scratch_dir("io_tmpdir");
  fs::path path;
  {
    ScopedEnv env("TMPDIR", d.string());
    dtes::io::TemporaryFile t("dtes-fig");
    path = t.path();
    EXPECT_EQ(path.parent_path(), d);
    EXPECT_EQ(path.filename().string().rfind("dtes-fig.", 0), 0u) << path;
    EXPECT_TRUE(fs::is_regular_file(path));
  }
  EXPECT_FALSE(fs::exists(path));
  ScopedEnv env("TMPDIR", (d / "missing").string());
  EXPECT_THROW(dtes::io::TemporaryFile("dtes-fig"), dtes::InputError);
}

// A report directory as a previous run left it.
static void old_report(const fs::path& r) {
  fs::create_directories(r / "figures");
  write_file_atomic(r / "m.md", "old report\n");
  write_file_atomic(r / "figures" / "kept.svg", "<svg>old</svg>");
  write_file_atomic(r / "figures" / "stale.svg", "<svg>stale</svg>");
}

TEST(IoOutput, StagedDirectoryIsInvisibleUntilCommitThenReplacesTheWholeReport) {
  const auto d = scratch_dir("io_staged_commit");
  const fs::path r = d / "report";
  old_report(r);
  dtes::io::StagedDirectory stage(r, {".md", ".svg"});
  EXPECT_EQ(stage.path().parent_path(), d);
  fs::create_directories(stage.path() / "figures");
  write_file_atomic(stage.path() / "m.md", "new report\n");
  write_file_atomic(stage.path() / "figures" / "kept.svg", "<svg>new</svg>");
  EXPECT_EQ(read_file(r / "m.md"), "old report\n");  // the old report is whole until commit
  EXPECT_TRUE(fs::exists(r / "figures" / "stale.svg"));
  stage.commit();
  EXPECT_EQ(read_file(r / "m.md"), "new report\n");
  EXPECT_EQ(read_file(r / "figures" / "kept.svg"), "<svg>new</svg>");
  EXPECT_EQ(names_in(r / "figures"), std::vector<std::string>{"kept.svg"});  // --only leaves no stale figure
  EXPECT_EQ(names_in(d), std::vector<std::string>{"report"});               // neither staging nor old copy left
}

TEST(IoOutput, StagedDirectoryAbandonedLeavesTheOldReportAndNoTrace) {
  const auto d = scratch_dir("io_staged_abort");
  const fs::path r = d / "report";
  old_report(r);
  try {
    dtes::io::StagedDirectory stage(r);
    write_file_atomic(stage.path() / "m.md", "half of a new report\n");
    throw std::runtime_error("a later output failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_file(r / "m.md"), "old report\n");
  EXPECT_EQ(names_in(r / "figures"), (std::vector<std::string>{"kept.svg", "stale.svg"}));
  EXPECT_EQ(names_in(d), std::vector<std::string>{"report"});
  {  // a new report under missing parents: abandoning it removes the parents it created
    dtes::io::StagedDirectory stage(d / "a" / "b" / "report");
    EXPECT_TRUE(fs::is_directory(d / "a" / "b"));
  }
  EXPECT_EQ(names_in(d), std::vector<std::string>{"report"});
}

TEST(IoOutput, StagedDirectoryCreatesANewReportAndFollowsASymlink) {
  const auto d = scratch_dir("io_staged_new");
  {
    dtes::io::StagedDirectory stage(d / "fresh/");
    write_file_atomic(stage.path() / "m.md", "first\n");
    stage.commit();
  }
  EXPECT_EQ(read_file(d / "fresh" / "m.md"), "first\n");
  fs::create_symlink("fresh", d / "latest");
  dtes::io::StagedDirectory stage(d / "latest");
  write_file_atomic(stage.path() / "m.md", "second\n");
  stage.commit();
  EXPECT_TRUE(fs::is_symlink(d / "latest"));
  EXPECT_EQ(read_file(d / "fresh" / "m.md"), "second\n");
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"fresh", "latest"}));
}

TEST(IoOutput, StagedDirectoryRefusesWhatIsNotAReportDirectory) {
  const auto d = scratch_dir("io_staged_refuse");
  old_report(d / "report");
  write_file_atomic(d / "report" / "thesis.docx", "precious");
  const std::string foreign =
      message_of<dtes::InputError>([&] { dtes::io::StagedDirectory s(d / "report", {".md", ".svg"}); });
  EXPECT_NE(foreign.find("thesis.docx"), std::string::npos) << foreign;
  EXPECT_TRUE(fs::exists(d / "report" / "thesis.docx"));
  write_file_atomic(d / "file.txt", "x");
  EXPECT_NE(message_of<dtes::InputError>([&] { dtes::io::StagedDirectory s(d / "file.txt"); }).find("not a directory"),
            std::string::npos);
  EXPECT_NE(message_of<dtes::InputError>([] { dtes::io::StagedDirectory s(""); }).find("empty"), std::string::npos);
  const fs::path cwd = fs::current_path();
  fs::current_path(d / "report" / "figures");
  const std::string here = message_of<dtes::InputError>([] { dtes::io::StagedDirectory s("."); });
  const std::string above = message_of<dtes::InputError>([&] { dtes::io::StagedDirectory s(d / "report"); });
  fs::current_path(cwd);
  EXPECT_NE(here.find("current directory"), std::string::npos) << here;
  EXPECT_NE(above.find("current directory"), std::string::npos) << above;
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"file.txt", "report"}));
}

// Report extensions alone do not make a report: the user's notes.txt, or a sub/other.json, in the directory named
// by --out would go with the old report. Only the report's own files (NAME.ext beside NAME.md, the command's own
// names) and its own subdirectories, one level deep, may be replaced.
TEST(IoOutput, StagedDirectoryKeepsADirectoryOfTheUsersFilesWithReportExtensions) {
  const auto d = scratch_dir("io_staged_users");
  const std::vector<std::string> ext = {".md", ".txt", ".json", ".svg", ".csv"};
  fs::create_directories(d / "notes");
  write_file_atomic(d / "notes" / "notes.txt", "keep");
  const std::string lone = message_of<dtes::InputError>([&] { dtes::io::StagedDirectory s(d / "notes", ext); });
  EXPECT_NE(lone.find("notes.txt, and no report"), std::string::npos) << lone;
  old_report(d / "mixed");
  write_file_atomic(d / "mixed" / "todo.txt", "keep");
  const std::string beside = message_of<dtes::InputError>([&] { dtes::io::StagedDirectory s(d / "mixed", ext); });
  EXPECT_NE(beside.find("todo.txt, which is not one of the report's files"), std::string::npos) << beside;
  old_report(d / "nested");
  fs::create_directories(d / "nested" / "sub");
  write_file_atomic(d / "nested" / "sub" / "other.json", "keep");
  const std::string sub = message_of<dtes::InputError>([&] { dtes::io::StagedDirectory s(d / "nested", ext); });
  EXPECT_NE(sub.find("sub, which is not a report's subdirectory"), std::string::npos) << sub;
  for (const char* kept : {"notes/notes.txt", "mixed/todo.txt", "nested/sub/other.json"})
    EXPECT_TRUE(fs::exists(d / kept)) << kept;
  // A report as the tools leave it is replaced: m.md with m.txt, m.summary.json, the manifest and figures/; and a
  // command's own names (optimize's best.json) when it says so.
  old_report(d / "report");
  for (const char* f : {"m.txt", "m.summary.json", "manifest.json"}) write_file_atomic(d / "report" / f, "old");
  EXPECT_NO_THROW(dtes::io::StagedDirectory(d / "report", ext));
  write_file_atomic(d / "report" / "best.json", "old");
  EXPECT_THROW(dtes::io::StagedDirectory(d / "report", ext), dtes::InputError);
  EXPECT_NO_THROW(dtes::io::StagedDirectory(d / "report", ext, {"figures", "manifest", "best"}));
}

TEST(IoOutput, StagedMapsPathsInsideTheReportOnly) {
  const auto d = scratch_dir("io_staged_map");
  dtes::io::StagedDirectory stage(d / "R");
  EXPECT_EQ(stage.staged(d / "R" / "trade.csv"), stage.path() / "trade.csv");
  EXPECT_EQ(stage.staged(d / "R" / "sub" / ".." / "x.csv"), stage.path() / "x.csv");
  EXPECT_EQ(stage.staged(d / "other.csv"), d / "other.csv");
  EXPECT_EQ(stage.staged(d / "R"), d / "R");
}

// The child builds outputs, then is killed by `sig`: it must die of that signal, with its temporary file, its
// staging directory and its half-written temporary all gone and the old report whole.
static void expect_cleanup_on(int sig, const std::string& name) {
  const auto d = scratch_dir("io_" + name);
  old_report(d / "report");
  EXPECT_TRUE(dtes::test::killed_after_making(sig, [&](const dtes::test::WaitForSignal& wait_for_signal) {
    ::setenv("TMPDIR", d.c_str(), 1);
    dtes::io::TemporaryFile scratch_file("dtes-fig");
    dtes::io::StagedDirectory stage(d / "report");
    fs::create_directories(stage.path() / "figures");
    write_file_atomic(stage.path() / "figures" / "new.svg", "<svg/>");
    dtes::io::PendingFile pending(d / "out.csv", "a,b\n");
    // report, its staging directory, the pending file's temporary, the scratch file
    wait_for_signal(fs::exists(scratch_file.path()) && names_in(d).size() == 4);
  }));
  EXPECT_EQ(names_in(d), std::vector<std::string>{"report"});
  EXPECT_EQ(read_file(d / "report" / "m.md"), "old report\n");
  EXPECT_EQ(names_in(d / "report" / "figures"), (std::vector<std::string>{"kept.svg", "stale.svg"}));
}

TEST(IoOutput, SigtermRemovesTemporariesAndStagingThenKills) { expect_cleanup_on(SIGTERM, "sigterm"); }
TEST(IoOutput, SigintRemovesTemporariesAndStagingThenKills) { expect_cleanup_on(SIGINT, "sigint"); }
// Issue #28: a closed terminal (ssh dropped) is handled as SIGTERM.
TEST(IoOutput, SighupRemovesTemporariesAndStagingThenKills) { expect_cleanup_on(SIGHUP, "sighup"); }

TEST(IoOutput, StagesOfDeadProcessesAreReclaimedLiveOnesKept) {
  const auto d = scratch_dir("io_stale_stage");
  const pid_t child = ::fork();  // a pid that surely has no process any more: a child we reaped
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const fs::path dead = d / (".R.staging-" + std::to_string(child) + "-0123456789abcdef");
  const fs::path live = d / (".R.staging-" + std::to_string(::getppid()) + "-0123456789abcdef");
  const fs::path other = d / (".Q.staging-" + std::to_string(child) + "-0123456789abcdef");  // another report's
  for (const auto& p : {dead, live, other}) fs::create_directories(p / "figures");
  {
    dtes::io::StagedDirectory stage(d / "R");
    EXPECT_EQ(stage.path().filename().string().rfind(".R.staging-" + std::to_string(::getpid()) + "-", 0), 0u);
    stage.commit();
  }
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
}

TEST(IoInputs, ContentHashIsFnv1a64AndEveryReadIsRecorded) {
  // The published FNV-1a 64-bit check values (Fowler, Noll, Vo: the FNV test suite): "" and "a".
  EXPECT_EQ(dtes::io::fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(dtes::io::fnv1a64_hex("a"), "af63dc4c8601ec8c");
  const auto d = scratch_dir("io_inputs_read");
  write_file_atomic(d / "t.csv", "a\n1\n");
  dtes::io::forget_inputs_read();
  (void)read_file(d / "t.csv");
  (void)dtes::io::read_scratch_file(d / "t.csv");  // the program's own scratch file is not an input
  const auto in = dtes::io::inputs_read();
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].file, (d / "t.csv").string());
  EXPECT_EQ(in[0].bytes, 4u);
  EXPECT_EQ(in[0].fnv1a64, dtes::io::fnv1a64_hex("a\n1\n"));
}

TEST(IoInputs, AnOutputOntoAnInputOrAnotherOutputIsRefusedByIdentity) {
  const auto d = scratch_dir("io_distinct");
  write_file_atomic(d / "in.json", "{}");
  fs::create_hard_link(d / "in.json", d / "alias.json");
  fs::create_symlink("in.json", d / "link.json");
  dtes::io::forget_inputs_read();
  (void)read_file(d / "in.json");
  auto refused = [](const std::vector<dtes::io::NamedPath>& outs) {
    try {
      dtes::io::check_outputs_distinct(outs);
    } catch (const dtes::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // the same file under another name (hard link, symbolic link) is the input
  for (const char* name : {"in.json", "alias.json", "link.json", "./in.json"}) {
    const std::string e = refused({{"--csv", d / name}});
    EXPECT_NE(e.find("is the input"), std::string::npos) << name << ": " << e;
    EXPECT_NE(e.find((d / "in.json").string()), std::string::npos) << e;
  }
  // two outputs that are one file, existing or not yet
  EXPECT_NE(refused({{"--out", d / "new.csv"}, {"--summary", d / "sub" / ".." / "new.csv"}}).find("the same file"),
            std::string::npos);
  // a report directory holding an input
  EXPECT_NE(refused({{"--report", d, true}}).find("holds the input"), std::string::npos);
  // devices may repeat; distinct new files are fine
  EXPECT_EQ(refused({{"--out", "/dev/null"}, {"--summary", "/dev/null"}}), "");
  EXPECT_EQ(refused({{"--out", d / "a.csv"}, {"--summary", d / "b.json"}, {"--report", d / "R", true}}), "");
}
