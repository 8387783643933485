// Outputs that never destroy what they land on: atomic files (PendingFile, write_file_atomic), whole directories
// swapped in at once (StagedDirectory), scratch files in $TMPDIR (TemporaryFile). Every error message carries
// strerror of the failing call, captured before any other call can change errno.
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <linux/magic.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/io_error.hpp"
#include "io_cleanup.hpp"
#include "io_output_shared.hpp"

namespace dtes::io {

namespace fs = std::filesystem;

namespace detail {

// The device failed a sound request (exit code 3); anything else is the user's choice of path (exit code 2).
static bool is_device_failure(int err) { return err == ENOSPC || err == EDQUOT || err == EIO || err == EFBIG; }

[[noreturn]] void fail(int err, const fs::path& file, std::string_view what) {
  const std::string msg = fmt::format("{}: {}: {}", file.string(), what, std::strerror(err));
  if (is_device_failure(err)) throw IoError(msg);
  throw InputError(msg);
}

fs::path dir_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

fs::path follow_link(const fs::path& link, const fs::path& requested) {
  std::error_code ec;
  const fs::path to = fs::read_symlink(link, ec);
  if (ec) fail(ec.value(), requested, "cannot follow the symbolic link");
  return to.is_absolute() ? to : dir_of(link) / to;
}

std::string without_trailing_slashes(std::string s) {
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

}  // namespace detail

using namespace detail;

namespace {

constexpr std::size_t kMaxNameStemBytes = 200;  // room for ".NAME.XXXXXXXXXXXXXXXX.tmp" within NAME_MAX (255)

// /proc/self/fd/N and friends are "magic" links: opening them reaches the open file, renaming over them is
// impossible, and their text ("pipe:[123]") is no path.
bool in_procfs(const fs::path& dir) {
  struct statfs s {};
  return ::statfs(dir.c_str(), &s) == 0 && s.f_type == PROC_SUPER_MAGIC;
}

std::string unique_suffix() {
  static std::atomic<std::uint64_t> counter{0};
  std::uint64_t x = (static_cast<std::uint64_t>(::getpid()) << 40) ^
                    static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
                    (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
  x ^= x >> 31;  // splitmix64 finaliser: spread the bits over the whole name
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 27;
  return fmt::format("{:016x}", x);
}

int write_all(int fd, std::string_view s) {  // 0 or the errno of the failing write
  const char* p = s.data();
  std::size_t left = s.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

void fsync_directory(const fs::path& dir) {  // makes the rename durable; best effort (not every fs allows it)
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

struct OutputTarget {
  fs::path path;         // the file to replace (a symlink's final target) or to write directly
  bool direct = false;   // device, FIFO, socket or /proc fd link: open and write, never rename
  bool exists = false;
  mode_t mode = 0;
};

OutputTarget resolve_output(const fs::path& requested) {
  if (requested.empty()) throw InputError("output file name is empty");
  fs::path p = requested;
  for (int hop = 0;; ++hop) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      const int err = errno;
      if (err != ENOENT) fail(err, requested, "cannot write");
      if (!p.has_filename())
        throw InputError(fmt::format("{}: names a directory (ends in '/'), expected a file name", requested.string()));
      return {p, false, false, 0};
    }
    if (S_ISLNK(st.st_mode)) {
      if (in_procfs(dir_of(p))) {
        if (::stat(requested.c_str(), &st) != 0) fail(errno, requested, "cannot write");
        if (S_ISDIR(st.st_mode))
          throw InputError(fmt::format("{}: is a directory, expected a file name", requested.string()));
        return {requested, true, true, st.st_mode};
      }
      if (hop >= kMaxSymlinkHops) fail(ELOOP, requested, "cannot write");
      p = follow_link(p, requested);
      continue;
    }
    if (S_ISDIR(st.st_mode))
      throw InputError(fmt::format("{}: is a directory, expected a file name", requested.string()));
    return {p, !S_ISREG(st.st_mode), true, st.st_mode};
  }
}

// A regular file behind a /proc fd link is appended to: that is where the shell's `>` or `>>` left its offset.
void write_direct(const fs::path& requested, mode_t mode,
                  const std::function<void(const PendingFile::ChunkWriter&)>& produce) {
  const int fd = ::open(requested.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | (S_ISREG(mode) ? O_APPEND : 0));
  if (fd < 0) fail(errno, requested, "cannot open for writing");
  int err = 0;
  try {
    produce([&](std::string_view chunk) { if (err == 0) err = write_all(fd, chunk); });
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err != 0) fail(err, requested, "write failed");
}

void remove_all_quietly(const fs::path& p) noexcept {
  std::error_code ec;
  fs::remove_all(p, ec);
}

// ".NAME.staging-PID-HEX" directories of processes that no longer exist (killed by SIGKILL, or by a signal whose
// handler could not run): removed before a new report is staged beside them. A live process's stage is left alone.
void reclaim_stale_stages(const fs::path& dir, const std::string& stem) {
  const std::string prefix = "." + stem + ".staging-";
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0 || rest.find_first_not_of("0123456789") != dash) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code type_ec;
    if (fs::is_directory(fs::symlink_status(it->path(), type_ec))) remove_all_quietly(it->path());
  }
}

// The missing ancestors of `dir`, created outermost first; each one created is appended to `created` (so the
// caller can remove them again) and registered for removal on a signal. Registered after mkdir succeeded, never
// before: a directory whose mkdir says EEXIST is someone else's (made meanwhile, or there all along) and a signal
// must not take it. InputError (or IoError) naming the directory that could not be made.
void create_missing_parents(const fs::path& dir, std::vector<CreatedDirectory>& created) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path d = dir; !d.empty() && !fs::exists(d, ec) && d != d.parent_path(); d = d.parent_path())
    missing.push_back(d);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) created.push_back({*it, cleanup::hold(*it, cleanup::Kind::created_directory)});
    else if (errno != EEXIST) fail(errno, *it, "cannot create the directory");
  }
}

// Not committed: the directories made for the output go again, deepest first, each only if empty.
void remove_created_parents(std::vector<CreatedDirectory>& created) noexcept {
  for (auto it = created.rbegin(); it != created.rend(); ++it) {
    ::rmdir(it->path.c_str());
    cleanup::release(it->slot);
  }
  created.clear();
}

// Committed: the directories hold the output now, and a later signal leaves them.
void keep_created_parents(std::vector<CreatedDirectory>& created) noexcept {
  for (const CreatedDirectory& d : created) cleanup::release(d.slot);
  created.clear();
}

}  // namespace

// ---- PendingFile / write_file_atomic -------------------------------------------------------------------------------

PendingFile::PendingFile(const fs::path& target, std::string content)
    : PendingFile(target, [text = std::move(content)](const ChunkWriter& write) { write(text); }) {}

PendingFile::PendingFile(const fs::path& target, std::function<void(const ChunkWriter&)> produce) : requested_(target) {
  const OutputTarget t = resolve_output(target);
  target_ = t.path;
  if (t.direct) {
    direct_ = true;
    direct_mode_ = t.mode;
    produce_ = std::move(produce);
    return;
  }
  const fs::path dir = dir_of(target_);
  const std::string stem = target_.filename().string().substr(0, kMaxNameStemBytes);
  // A failure from here on throws out of the constructor (the destructor does not run): the parents it created go
  // with it.
  try {
    create_missing_parents(dir, created_parents_);
  } catch (...) {
    remove_created_parents(created_parents_);
    throw;
  }
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    temp_ = dir / fmt::format(".{}.{}.tmp", stem, unique_suffix());
    slot_ = cleanup::hold(temp_, cleanup::Kind::file);  // before creating it: a signal in between leaves nothing
    fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      const int err = errno;
      cleanup::release(slot_);
      slot_ = -1;
      if (err != EEXIST || attempt > 100) {
        remove_created_parents(created_parents_);
        fail(err, requested_, fmt::format("cannot create a file in {}", dir.string()));
      }
    }
  }
  if (t.exists) ::fchmod(fd, t.mode & 07777);  // the replacement keeps the old file's permissions
  int err = 0;
  try {
    produce([&](std::string_view chunk) { if (err == 0) err = write_all(fd, chunk); });
  } catch (...) {  // the content could not be made (an input refused while streaming): nothing is left behind
    ::close(fd);
    ::unlink(temp_.c_str());
    cleanup::release(slot_);
    slot_ = -1;
    remove_created_parents(created_parents_);
    throw;
  }
  if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
  if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err != 0) {
    ::unlink(temp_.c_str());
    cleanup::release(slot_);
    remove_created_parents(created_parents_);
    fail(err, requested_, "write failed");
  }
}

void PendingFile::commit() {
  if (committed_) return;
  if (direct_) {
    write_direct(requested_, direct_mode_, produce_);
  } else if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    fail(err, requested_, "cannot move the new file into place");  // the destructor removes the temporary
  } else {
    cleanup::release(slot_);
    slot_ = -1;
    keep_created_parents(created_parents_);
    fsync_directory(dir_of(target_));
  }
  committed_ = true;
}

PendingFile::~PendingFile() {
  if (!committed_ && !direct_) {
    ::unlink(temp_.c_str());
    remove_created_parents(created_parents_);
  }
  cleanup::release(slot_);
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  PendingFile file(path, content);
  file.commit();
}

void create_directories(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail(ec.value(), dir, "cannot create the directory");  // a full inode table (ENOSPC) is exit code 3
}

// ---- StagedDirectory -----------------------------------------------------------------------------------------------

StagedDirectory::StagedDirectory(const fs::path& target, std::vector<std::string> replaceable_extensions,
                                 std::vector<std::string> own_names)
    : requested_(without_trailing_slashes(target.string())) {
  const ReportTarget t = report_target(requested_, replaceable_extensions, own_names);
  target_ = t.path;
  const fs::path dir = dir_of(target_);
  try {
    create_missing_parents(dir, created_parents_);
  } catch (...) {
    abandon();
    throw;
  }
  const std::string stem = target_.filename().string().substr(0, kMaxNameStemBytes);
  reclaim_stale_stages(dir, stem);
  for (int attempt = 0;; ++attempt) {
    stage_ = dir / fmt::format(".{}.staging-{}-{}", stem, ::getpid(), unique_suffix());
    slot_ = cleanup::hold(stage_, cleanup::Kind::tree);
    if (::mkdir(stage_.c_str(), 0777) == 0) break;
    const int err = errno;
    cleanup::release(slot_);
    slot_ = -1;
    if (err != EEXIST || attempt > 100) {
      stage_.clear();
      abandon();
      fail(err, requested_, fmt::format("cannot create a staging directory in {}", dir.string()));
    }
  }
  if (t.exists) ::chmod(stage_.c_str(), t.mode & 07777);
}

fs::path StagedDirectory::staged(const fs::path& file) const {
  const fs::path f = fs::absolute(file).lexically_normal();
  for (const fs::path& root : {requested_, target_}) {
    const fs::path rel = f.lexically_relative(fs::absolute(root).lexically_normal());
    if (!rel.empty() && rel != "." && *rel.begin() != "..") return stage_ / rel;
  }
  return file;
}

void StagedDirectory::commit() {
  if (committed_) throw std::logic_error("StagedDirectory::commit called twice");
  struct stat st {};
  if (::lstat(target_.c_str(), &st) != 0) {
    if (::rename(stage_.c_str(), target_.c_str()) != 0) fail(errno, requested_, "cannot move the new report in");
  } else if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    remove_all_quietly(stage_);  // now the old report
  } else {
    const int err = errno;
    if (err != EINVAL && err != ENOSYS && err != EOPNOTSUPP) fail(err, requested_, "cannot swap the new report in");
    // No atomic exchange on this file system: a short window in which only the old report (aside) exists.
    const fs::path aside = dir_of(target_) / fmt::format(".{}.old-{}", target_.filename().string().substr(0, kMaxNameStemBytes),
                                                         unique_suffix());
    if (::rename(target_.c_str(), aside.c_str()) != 0) fail(errno, requested_, "cannot move the old report aside");
    if (::rename(stage_.c_str(), target_.c_str()) != 0) {
      const int move_err = errno;
      ::rename(aside.c_str(), target_.c_str());
      fail(move_err, requested_, "cannot move the new report in");
    }
    remove_all_quietly(aside);
  }
  committed_ = true;
  cleanup::release(slot_);
  slot_ = -1;
  keep_created_parents(created_parents_);
  fsync_directory(dir_of(target_));
}

void StagedDirectory::abandon() noexcept {
  if (!stage_.empty()) remove_all_quietly(stage_);
  cleanup::release(slot_);
  slot_ = -1;
  remove_created_parents(created_parents_);
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) abandon();
}

// ---- TemporaryFile -------------------------------------------------------------------------------------------------

TemporaryFile::TemporaryFile(const std::string& prefix) {
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec);
  if (ec) throw InputError(fmt::format("temporary directory (TMPDIR): {}", ec.message()));
  for (int attempt = 0;; ++attempt) {
    path_ = dir / fmt::format("{}.{}", prefix, unique_suffix());
    slot_ = cleanup::hold(path_, cleanup::Kind::file);
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd >= 0) {
      ::close(fd);
      return;
    }
    const int err = errno;
    cleanup::release(slot_);
    slot_ = -1;
    if (err != EEXIST || attempt > 100) fail(err, path_, "cannot create a temporary file");
  }
}

TemporaryFile::~TemporaryFile() {
  ::unlink(path_.c_str());
  cleanup::release(slot_);
}

}  // namespace dtes::io
