// Which existing directory a report may replace as a whole (StagedDirectory, check_report_directory): one holding
// only a report's own files, never the current directory or one of its ancestors, a home directory or notes.
#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "io_output_shared.hpp"

namespace dtes::io {

namespace fs = std::filesystem;
using namespace detail;

namespace {

constexpr std::size_t kMaxReportEntries = 10000;

// Our own leftovers of an interrupted write (".NAME.XXXX.tmp") may be replaced with the report they belong to.
bool is_leftover_temporary(const fs::path& file) {
  const std::string n = file.filename().string();
  return n.size() > 5 && n[0] == '.' && n.ends_with(".tmp");
}

// What a report directory holds: the report's own files NAME.ext (one stem per .md, e.g. m.md, m.txt,
// m.summary.json), the command's own names beside them (manifest.json, optimize's best.json …) and its own
// subdirectories (figures/ …), one level deep. A file with a report extension is not enough: notes.txt or a
// sub/other.json of the user's would go with the old report.
std::string first_stem(const fs::path& file) {
  const std::string n = file.filename().string();
  return n.substr(0, n.find('.'));
}

void check_replaceable(const fs::path& dir, const std::vector<std::string>& extensions,
                       const std::vector<std::string>& own_names, const fs::path& requested) {
  auto refuse = [&](const fs::path& entry, const char* why) {
    throw InputError(fmt::format("{}: exists and holds {}, {} (a report replaces the whole directory); move it away "
                                 "or name another directory",
                                 requested.string(), entry.lexically_relative(dir).string(), why));
  };
  // An own name matches by its stem: "grid.csv" (the sweep's --out) owns grid.csv and grid.summary.json.
  auto own = [&](const std::string& name) {
    return std::any_of(own_names.begin(), own_names.end(), [&](const std::string& n) { return first_stem(n) == name; });
  };
  std::error_code ec;
  std::vector<std::string> report_stems;
  std::vector<fs::path> top_files;
  std::size_t entries = 0;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (++entries > kMaxReportEntries)
      throw InputError(fmt::format("{}: holds more than {} files, which is not a report; name another directory",
                                   requested.string(), kMaxReportEntries));
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    if (is_leftover_temporary(it->path())) continue;
    if (fs::is_directory(st)) {
      if (it.depth() > 0 || !own(it->path().filename().string())) refuse(it->path(), "which is not a report's subdirectory");
      continue;
    }
    const std::string ext = it->path().extension().string();
    if (!fs::is_regular_file(st) || std::find(extensions.begin(), extensions.end(), ext) == extensions.end())
      refuse(it->path(), "which is not a report file");
    if (it.depth() > 0) continue;
    top_files.push_back(it->path());
    if (ext == ".md") report_stems.push_back(first_stem(it->path()));
  }
  if (ec) fail(ec.value(), requested, "cannot list the directory");
  for (const fs::path& f : top_files) {
    const std::string stem = first_stem(f);
    if (!own(stem) && std::find(report_stems.begin(), report_stems.end(), stem) == report_stems.end())
      refuse(f, report_stems.empty() ? "and no report (no .md file)" : "which is not one of the report's files");
  }
}

}  // namespace

namespace detail {

ReportTarget report_target(const fs::path& requested, const std::vector<std::string>& replaceable_extensions,
                           const std::vector<std::string>& own_names) {
  if (requested.empty()) throw InputError("output directory name is empty");
  ReportTarget t{requested};
  struct stat st {};
  for (int hop = 0;; ++hop) {  // a symlink to a report directory is kept; the directory it names is replaced
    if (::lstat(t.path.c_str(), &st) != 0) {
      const int err = errno;
      if (err != ENOENT) fail(err, requested, "cannot use as the report directory");
      return t;
    }
    if (!S_ISLNK(st.st_mode)) break;
    if (hop >= kMaxSymlinkHops) fail(ELOOP, requested, "cannot use as the report directory");
    t.path = follow_link(t.path, requested);
  }
  if (!S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: exists and is not a directory", requested.string()));
  t.exists = true;
  t.mode = st.st_mode;
  std::error_code ec;
  t.path = fs::canonical(t.path, ec);
  if (ec) fail(ec.value(), requested, "cannot use as the report directory");
  const fs::path cwd = fs::canonical(fs::current_path());
  const fs::path rel = cwd.lexically_relative(t.path);  // "." or "sub/dir" when the swap would pull the cwd away
  if (t.path == t.path.root_path() || (!rel.empty() && *rel.begin() != ".."))
    throw InputError(fmt::format("{}: is the current directory or contains it; a report replaces its whole "
                                 "directory, so name one of its own",
                                 requested.string()));
  if (!replaceable_extensions.empty()) check_replaceable(t.path, replaceable_extensions, own_names, requested);
  return t;
}

}  // namespace detail

void check_report_directory(const fs::path& target, const std::vector<std::string>& replaceable_extensions,
                            const std::vector<std::string>& own_names) {
  (void)report_target(without_trailing_slashes(target.string()), replaceable_extensions, own_names);
}

}  // namespace dtes::io
