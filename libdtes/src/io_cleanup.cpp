// Removal of temporary outputs on SIGINT/SIGTERM/SIGHUP, and then of the directories the run made for them (deepest
// first, each only if empty: the file system as it was before the run). The handler may only use async-signal-safe
// calls, so the registry is a fixed array of fixed-size path buffers (no allocation, no locks) and a staging
// directory is removed with openat/getdents64/unlinkat; afterwards the previous disposition is restored and the
// signal raised again, so the process still dies of the signal (exit status 130/143 in a shell) or the previous
// handler runs.
#include "io_cleanup.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>

namespace dtes::io::cleanup {
namespace {

constexpr int kSlots = 64;           // concurrent outputs of one process and the directories made for them
constexpr std::size_t kPathBytes = 4096;
constexpr int kMaxTreeDepth = 8;     // a report directory is two levels deep

enum State : int { free_slot = 0, filling = 1, live_file = 2, live_tree = 3, live_directory = 4 };

struct Slot {
  std::atomic<int> state{free_slot};
  char path[kPathBytes];
};
Slot g_slots[kSlots];

struct sigaction g_previous_int, g_previous_term, g_previous_hup;
std::once_flag g_installed;

bool is_dot_entry(const char* n) { return n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0')); }

// Layout of the records getdents64 fills in (linux/dirent.h).
struct LinuxDirent64 {
  unsigned long long d_ino;
  long long d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

// rm -r of `name` relative to `parent_fd`, async-signal-safe (no opendir, no allocation).
void remove_tree_at(int parent_fd, const char* name, int depth) {
  if (::unlinkat(parent_fd, name, 0) == 0 || errno == ENOENT) return;
  if (depth >= kMaxTreeDepth) return;
  const int fd = ::openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buf[2048];
  // Entries removed while listing can shift the directory offsets: list again until a pass removes nothing.
  for (int pass = 0; pass < 16; ++pass) {
    bool removed = false;
    ::lseek(fd, 0, SEEK_SET);
    for (long n; (n = ::syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0;) {
      for (long off = 0; off < n;) {
        const auto* d = reinterpret_cast<const LinuxDirent64*>(buf + off);
        off += d->d_reclen;
        if (is_dot_entry(d->d_name)) continue;
        remove_tree_at(fd, d->d_name, depth + 1);
        removed = true;
      }
    }
    if (!removed) break;
  }
  ::close(fd);
  ::unlinkat(parent_fd, name, AT_REMOVEDIR);
}

// The directories the run created, once the files and trees in them are gone: the deepest first (a directory's path
// is longer than its parent's), so a chain new/deeper/report goes whole; rmdir removes only an empty one, so one
// that holds anything else (a file another program put there meanwhile) stays.
void remove_created_directories() {
  bool tried[kSlots] = {};
  for (;;) {
    int deepest = -1;
    std::size_t longest = 0;
    for (int i = 0; i < kSlots; ++i) {
      if (tried[i] || g_slots[i].state.load(std::memory_order_acquire) != live_directory) continue;
      const std::size_t n = std::strlen(g_slots[i].path);
      if (deepest < 0 || n > longest) { deepest = i; longest = n; }
    }
    if (deepest < 0) return;
    tried[deepest] = true;
    ::rmdir(g_slots[deepest].path);
  }
}

void on_signal(int sig) {
  const int saved_errno = errno;
  for (auto& s : g_slots) {
    const int state = s.state.load(std::memory_order_acquire);
    if (state == live_file) ::unlink(s.path);
    else if (state == live_tree) remove_tree_at(AT_FDCWD, s.path, 0);
  }
  remove_created_directories();
  ::sigaction(sig, sig == SIGINT ? &g_previous_int : sig == SIGHUP ? &g_previous_hup : &g_previous_term, nullptr);
  errno = saved_errno;
  ::raise(sig);  // blocked until this handler returns, then handled as before we were installed
}

void install_one(int sig, struct sigaction& previous) {
  if (::sigaction(sig, nullptr, &previous) != 0) return;
  if (!(previous.sa_flags & SA_SIGINFO) && previous.sa_handler == SIG_IGN) return;  // nohup'd: stay ignored
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaddset(&sa.sa_mask, SIGHUP);
  sa.sa_flags = SA_RESTART;
  ::sigaction(sig, &sa, nullptr);
}

}  // namespace

int hold(const std::filesystem::path& path, Kind kind) {
  std::call_once(g_installed, [] {
    install_one(SIGINT, g_previous_int);
    install_one(SIGTERM, g_previous_term);
    install_one(SIGHUP, g_previous_hup);  // the terminal closed (ssh dropped): as SIGTERM
  });
  const std::string abs = std::filesystem::absolute(path).string();
  if (abs.size() >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = free_slot;
    if (!g_slots[i].state.compare_exchange_strong(expected, filling, std::memory_order_acquire)) continue;
    std::memcpy(g_slots[i].path, abs.c_str(), abs.size() + 1);
    g_slots[i].state.store(kind == Kind::file ? live_file : kind == Kind::tree ? live_tree : live_directory,
                           std::memory_order_release);
    return i;
  }
  return -1;
}

void release(int slot) {
  if (slot >= 0 && slot < kSlots) g_slots[slot].state.store(free_slot, std::memory_order_release);
}

}  // namespace dtes::io::cleanup
