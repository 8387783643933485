// What a run read, and outputs that must not land on it (issue #28): the record of every input read_file read (name,
// identity, content hash) and the check that refuses an output onto an input or onto another output, by file
// identity (st_dev, st_ino) rather than by name, before anything is computed.
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <mutex>

#include "dtes/error.hpp"
#include "dtes/io.hpp"

namespace dtes::io {
namespace {

namespace fs = std::filesystem;

std::mutex g_inputs_mutex;  // sweeps parse their points' missions (and read tables) on every core
std::vector<InputRead> g_inputs;
std::vector<InputsReadDuring*> g_calls;  // the InputsReadDuring alive (under g_inputs_mutex)

void add_once(std::vector<InputRead>& list, const InputRead& r) {
  for (const auto& e : list)
    if (e.file == r.file && e.fnv1a64 == r.fnv1a64) return;
  list.push_back(r);
}

struct Identity {
  bool exists = false, regular = false, directory = false;
  std::uint64_t device = 0, inode = 0;
};

Identity identity_of(const fs::path& p) {  // through symlinks, as a write or read reaches the file
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return {};
  return {true, S_ISREG(st.st_mode), S_ISDIR(st.st_mode), static_cast<std::uint64_t>(st.st_dev),
          static_cast<std::uint64_t>(st.st_ino)};
}

std::string canonical_name(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal().string() : c.string();
}

// `inner` lies inside directory `dir` (both canonical names).
bool inside(const std::string& inner, const std::string& dir) {
  return inner.size() > dir.size() && inner.compare(0, dir.size(), dir) == 0 &&
         (dir.back() == '/' || inner[dir.size()] == '/');
}

std::string quoted(const NamedPath& n) { return fmt::format("{} ({})", n.path.string(), n.role); }

}  // namespace

std::string fnv1a64_hex(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

// Called by read_file (io.cpp) for every file it read whole.
void record_input_read(const fs::path& path, std::uint64_t device, std::uint64_t inode, bool regular,
                       std::string_view content) {
  note_input_read({path.string(), device, inode, regular, content.size(), fnv1a64_hex(content)});
}

void note_input_read(const InputRead& r) {
  std::lock_guard lock(g_inputs_mutex);
  for (InputsReadDuring* call : g_calls) add_once(call->reads_, r);
  add_once(g_inputs, r);
}

InputsReadDuring::InputsReadDuring() {
  std::lock_guard lock(g_inputs_mutex);
  g_calls.push_back(this);
}

InputsReadDuring::~InputsReadDuring() {
  std::lock_guard lock(g_inputs_mutex);
  g_calls.erase(std::find(g_calls.begin(), g_calls.end(), this));
}

std::vector<InputRead> InputsReadDuring::reads() const {
  std::lock_guard lock(g_inputs_mutex);
  return reads_;
}

std::optional<InputRead> last_read_of(const std::string& file) {
  std::lock_guard lock(g_inputs_mutex);
  for (auto it = g_inputs.rbegin(); it != g_inputs.rend(); ++it)
    if (it->file == file) return *it;
  return std::nullopt;
}

std::vector<InputRead> inputs_read() {
  std::lock_guard lock(g_inputs_mutex);
  return g_inputs;
}

void forget_inputs_read() {
  std::lock_guard lock(g_inputs_mutex);
  g_inputs.clear();
}

fs::path output_target(const fs::path& path) {
  fs::path p = path;
  for (int hop = 0; hop < 40; ++hop) {
    std::error_code ec;
    if (!fs::is_symlink(p, ec)) return p;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) return p;
    p = to.is_absolute() ? to : (p.has_parent_path() ? p.parent_path() : fs::path(".")) / to;
  }
  return p;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string describe_output(const fs::path& path) {
  const fs::path target = output_target(path);
  if (target == path) return path.string();
  return fmt::format("{} (through the link {})", target.lexically_normal().string(), path.string());
}

void check_outputs_distinct(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  check_outputs_distinct(outputs, inputs, inputs_read());
}

void check_outputs_distinct(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs,
                            const std::vector<InputRead>& reads) {
  struct Entry {
    NamedPath named;
    Identity id;
    std::string name;  // canonical
  };
  auto entry = [](const NamedPath& n) { return Entry{n, identity_of(n.path), canonical_name(n.path)}; };
  std::vector<Entry> ins;
  for (const auto& n : inputs) ins.push_back(entry(n));
  for (const auto& r : reads) {
    Entry e = entry({"an input the run read", r.file});
    if (r.regular) e.id = {true, true, false, r.device, r.inode};  // the file as it was read
    ins.push_back(std::move(e));
  }
  std::vector<Entry> outs;
  for (const auto& n : outputs) {
    if (n.path.empty()) throw InputError(fmt::format("{}: the name is empty (expected a path)", n.role));
    outs.push_back(entry(n));
  }
  auto same = [](const Entry& a, const Entry& b) {
    if (a.id.exists && b.id.exists) return a.id.device == b.id.device && a.id.inode == b.id.inode;
    return a.name == b.name;  // a name that does not exist yet is one file to both
  };
  for (std::size_t i = 0; i < outs.size(); ++i) {
    const Entry& o = outs[i];
    const bool shared_ok = o.id.exists && !o.id.regular && !o.id.directory;  // /dev/null, a FIFO, a terminal
    for (const Entry& in : ins) {
      if (shared_ok || !(in.id.regular || !in.id.exists)) continue;
      if (same(o, in))
        throw InputError(fmt::format("{}: is the input {}; writing it would replace what the run reads (name "
                                     "another output)", quoted(o.named), quoted(in.named)));
      if (o.named.directory && inside(in.name, o.name))
        throw InputError(fmt::format("{}: holds the input {}; the report replaces its whole directory (name another "
                                     "directory)", quoted(o.named), quoted(in.named)));
    }
    for (std::size_t j = 0; j < i; ++j)
      if (!shared_ok && same(o, outs[j]))
        throw InputError(fmt::format("{} and {}: the same file; one output would replace the other (name two "
                                     "files)", quoted(outs[j].named), quoted(o.named)));
  }
}

}  // namespace dtes::io
