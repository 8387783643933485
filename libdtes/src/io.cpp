#include "dtes/io.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "dtes/error.hpp"
#include "dtes/io_error.hpp"

namespace dtes {

void throw_file_error(const std::string& file, std::size_t line, const std::string& what) {
  throw InputError(fmt::format("{}:{}: {}", file, line, what));
}

namespace io {

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::string_view without_bom(std::string_view text) {
  return text.starts_with(kUtf8Bom) ? text.substr(kUtf8Bom.size()) : text;
}

[[noreturn]] void throw_too_large(const std::filesystem::path& path, std::size_t max_bytes) {
  throw InputError(fmt::format("{}: larger than {} MiB, not a mission or table file", path.string(), max_bytes >> 20));
}

std::string read_whole_file(const std::filesystem::path& path, std::size_t max_bytes, bool record);

}  // namespace

// io_inputs.cpp: the record of what a run read.
void record_input_read(const std::filesystem::path& path, std::uint64_t device, std::uint64_t inode, bool regular,
                       std::string_view content);

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  return read_whole_file(path, max_bytes, true);
}
std::string read_scratch_file(const std::filesystem::path& path) {
  return read_whole_file(path, kMaxInputFileBytes, false);
}

namespace {
// POSIX calls rather than an ifstream: an ifstream opens a directory without complaint, reads /dev/zero until memory
// runs out, and leaves errno unspecified.
std::string read_whole_file(const std::filesystem::path& path, std::size_t max_bytes, bool record) {
  if (path.empty()) throw InputError("input file name is empty");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw InputError(fmt::format("{}: cannot open: {}", path.string(), std::strerror(err)));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    throw InputError(fmt::format("{}: cannot read: {}", path.string(), std::strerror(err)));
  }
  if (S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: is a directory, expected a file", path.string()));
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw_too_large(path, max_bytes);
  std::string text;
  if (S_ISREG(st.st_mode)) text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      const std::string msg = fmt::format("{}: cannot read: {}", path.string(), std::strerror(err));
      if (err == EIO) throw IoError(msg);
      throw InputError(msg);
    }
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) throw_too_large(path, max_bytes);  // devices, pipes
    text.append(buf, static_cast<std::size_t>(n));
  }
  if (record)
    record_input_read(path, static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino),
                      S_ISREG(st.st_mode), text);
  if (text.starts_with(kUtf8Bom)) text.erase(0, kUtf8Bom.size());
  return text;
}
}  // namespace

// The nearest ancestor of `start` (itself included) holding share/dtes/: <prefix>/share/dtes for <prefix>/bin/dtes
// or <prefix>/lib/libdtes_core.so, build/share/dtes for build/dtes and build/tests/<module>/test_*. Empty if none.
static std::filesystem::path data_root_above(std::filesystem::path start) {
  std::error_code ec;
  for (auto dir = start; !dir.empty(); dir = dir.parent_path()) {
    if (std::filesystem::is_directory(dir / "share" / "dtes", ec)) return dir / "share" / "dtes";
    if (dir == dir.parent_path()) break;
  }
  return {};
}

// Where this code runs from: the shared library holding data_file (dladdr) if dtes::core is one, else the
// executable it is linked into (/proc/self/exe). Nothing depends on the path the sources were built at.
static std::vector<std::filesystem::path> running_binaries() {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&data_file), &info) && info.dli_fname && info.dli_fname[0] == '/')
    if (auto lib = std::filesystem::canonical(info.dli_fname, ec); !ec) out.push_back(lib);
  // In a static link dladdr names the executable itself: keep it once.
  if (auto exe = std::filesystem::read_symlink("/proc/self/exe", ec); !ec && (out.empty() || out.back() != exe))
    out.push_back(exe);
  return out;
}

// The install's share/dtes as a program built on an installed DTES knows it: dtesConfig.cmake compiles
// cmake/dtes_installed_data_dir.cpp into every program that links dtes::core from an install, defining this with
// the install's dtes_DATA_DIR. Weak: undefined (null) in the build tree and in the install's own bin/dtes.
extern "C" const char* dtes_installed_data_dir() __attribute__((weak));

bool path_exists(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

// data_file past $DTES_DATA_DIR: the share/dtes/ above the running binaries (or the install built against).
static std::filesystem::path shipped_data_file(const std::string& name) {
  std::string looked;
  for (const auto& binary : running_binaries()) {
    const auto root = data_root_above(binary.parent_path());
    if (root.empty()) {
      looked += fmt::format("{}no share/dtes/ above {}", looked.empty() ? "" : "; ", binary.string());
      continue;
    }
    const auto p = root / name;
    if (path_exists(p)) return p;
    looked += fmt::format("{}{} (from {})", looked.empty() ? "" : "; ", p.string(), binary.string());
  }
  if (dtes_installed_data_dir && dtes_installed_data_dir()) {  // a program of one's own, outside the install
    const auto p = std::filesystem::path(dtes_installed_data_dir()) / name;
    if (path_exists(p)) return p;
    looked += fmt::format("{}{} (the install it was built against)", looked.empty() ? "" : "; ", p.string());
  }
  throw InputError(fmt::format("shipped data table \"{}\" not found: looked for {}; set DTES_DATA_DIR to an "
                               "installed <prefix>/share/dtes", name, looked.empty() ? "nothing" : looked));
}

std::filesystem::path data_file(const std::string& name) {
  if (const char* env = std::getenv("DTES_DATA_DIR"); env && *env) {
    const auto p = std::filesystem::path(env) / name;
    if (!path_exists(p))
      throw InputError(fmt::format("{}: shipped data table \"{}\" not found in $DTES_DATA_DIR ({}; expected the "
                                   "layout of an installed share/dtes: <module>/<table>)", p.string(), name, env));
    return p;
  }
  // The binaries and the share/dtes/ above them do not move while the process runs: each name is resolved once
  // (dladdr, canonical paths, a stat per ancestor) and shared by every thread, not once per sweep point. A name not
  // found is not cached (the error is raised again, the same).
  static std::mutex mutex;
  static std::unordered_map<std::string, std::filesystem::path> resolved;
  {
    std::lock_guard lock(mutex);
    if (auto it = resolved.find(name); it != resolved.end()) return it->second;
  }
  auto p = shipped_data_file(name);
  std::lock_guard lock(mutex);
  return resolved.emplace(name, std::move(p)).first->second;
}

bool parse_number(std::string token, double& out) {
  if (token.empty()) return false;
  // Decimal only (after strtod's leading blanks): strtod would read hexadecimal too, "0x1d" with the Fortran 'd'
  // below turned into 'e' as 0x1e = 30, not 29.
  const std::size_t first = token.find_first_not_of(" \t");
  if (first == std::string::npos || token.find_first_not_of("0123456789+-.eEdD", first) != std::string::npos)
    return false;
  std::replace(token.begin(), token.end(), 'D', 'E');
  std::replace(token.begin(), token.end(), 'd', 'e');
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  out = std::strtod(begin, &end);
  // nan, inf and overflow are not table values.
  return end == begin + token.size() && errno != ERANGE && std::isfinite(out);
}

// What a message may quote from a table file: a cell that looks like a (mistyped) number, a header that looks like
// column names. Anything else may be a file that is not a table at all (a key file given by mistake) and is only
// described, never echoed.
static bool one_of(std::string_view set, unsigned char c) { return c != 0 && set.find(static_cast<char>(c)) != set.npos; }

static bool number_like(const std::string& cell) {
  if (cell.empty() || cell.size() > 24) return false;
  return std::all_of(cell.begin(), cell.end(), [](unsigned char c) { return std::isalnum(c) || one_of("+-._%*/()", c); });
}

static bool name_like(const std::string& column) {
  if (column.size() > 48) return false;
  return std::all_of(column.begin(), column.end(),
                     [](unsigned char c) { return std::isalnum(c) || one_of(" +-._%*/()[]^", c); });
}

static std::string column_label(const std::vector<std::string>& columns, std::size_t i) {
  return i < columns.size() && name_like(columns[i]) && !columns[i].empty() ? " (" + columns[i] + ")" : "";
}

std::size_t NumericTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  constexpr std::size_t kMaxListed = 16;
  const bool header_like = columns.size() <= kMaxListed && std::all_of(columns.begin(), columns.end(), name_like);
  std::string have;
  for (const auto& c : columns) have += (have.empty() ? "" : ", ") + c;
  throw InputError(header_like ? fmt::format("{}:{}: no column \"{}\" (columns: {})", file, header_line, name, have)
                               : fmt::format("{}:{}: no column \"{}\" (this line, taken as the header, does not "
                                             "look like column names: is it a table?)",
                                             file, header_line, name));
}

std::vector<double> NumericTable::column(std::size_t index) const {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r.at(index));
  return out;
}

static std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

static std::vector<std::string> split(const std::string& line, bool csv) {
  if (csv) return split_csv_line(line);
  std::vector<std::string> out;
  std::istringstream ss(line);
  for (std::string t; ss >> t;) out.push_back(t);
  return out;
}

static NumericTable parse_table(const std::string& text, const std::string& name, bool csv) {
  NumericTable t;
  t.file = name;
  const std::string_view body = without_bom(text);  // as the JSON reader accepts a BOM, so do tables
  // Control bytes (NUL, ...) mean a binary file: say so instead of quoting garbage cell by cell.
  const auto binary = std::find_if(body.begin(), body.end(), [](unsigned char c) {
    return (c < 0x20 && !one_of("\t\n\r\f\v", c)) || c == 0x7F;
  });
  if (binary != body.end())
    throw_file_error(name, 1 + static_cast<std::size_t>(std::count(body.begin(), binary, '\n')),
                     fmt::format("not a text table (control byte 0x{:02X})", static_cast<unsigned char>(*binary)));
  std::istringstream in{std::string(body)};
  std::string line;
  std::size_t lineno = 0;
  std::size_t width = 0;
  bool header_done = !csv;
  while (std::getline(in, line)) {
    ++lineno;
    std::string s = trim(line);
    if (s.empty() || s[0] == '#' || (!csv && s[0] == '!')) continue;
    auto cells = split(s, csv);
    if (!header_done) {
      t.columns = cells;
      t.header_line = lineno;
      width = cells.size();
      header_done = true;
      continue;
    }
    if (width == 0) width = cells.size();
    if (cells.size() != width)
      throw_file_error(name, lineno, fmt::format("expected {} columns, found {}", width, cells.size()));
    std::vector<double> row;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v;
      if (!parse_number(cells[i], v))
        throw_file_error(name, lineno,
                         fmt::format("column {}{}: expected a number, got {}", i + 1, column_label(t.columns, i),
                                     cells[i].empty()        ? std::string("an empty cell")
                                     : number_like(cells[i]) ? "\"" + cells[i] + "\""
                                                             : fmt::format("{} characters of text", cells[i].size())));
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.line_of_row.push_back(lineno);
  }
  // An empty file has no line 0 to name: said at line 1.
  if (lineno == 0) throw_file_error(name, 1, csv ? "empty file (expected a header line, then rows)" : "empty file");
  if (csv && !header_done) throw_file_error(name, lineno, "no header line");
  if (t.rows.empty()) throw_file_error(name, lineno, "no data rows");
  return t;
}

NumericTable parse_csv_table(const std::string& text, const std::string& name) { return parse_table(text, name, true); }
NumericTable read_csv_table(const std::filesystem::path& path) {
  return parse_csv_table(read_file(path), path.string());
}
NumericTable parse_whitespace_table(const std::string& text, const std::string& name) {
  return parse_table(text, name, false);
}

}  // namespace io
}  // namespace dtes
