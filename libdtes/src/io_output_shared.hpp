#pragma once
// Private to libdtes: what io_output.cpp (the outputs) and io_report_directory.cpp (which directory a report may
// replace) share.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dtes::io::detail {

inline constexpr int kMaxSymlinkHops = 40;  // as the kernel's ELOOP limit

// "FILE: WHAT: strerror(err)": IoError for a failing device (a full disk, a quota, EIO: exit code 3), else InputError.
[[noreturn]] void fail(int err, const std::filesystem::path& file, std::string_view what);
std::filesystem::path dir_of(const std::filesystem::path& p);  // the parent, or "."
// The target of the symbolic link `link` (relative to its directory); `requested` is the name errors give.
std::filesystem::path follow_link(const std::filesystem::path& link, const std::filesystem::path& requested);
std::string without_trailing_slashes(std::string s);

// The directory a report `requested` (without trailing slashes) replaces, and whether it exists: InputError for
// everything the StagedDirectory constructor refuses (io.hpp), found before anything is created.
struct ReportTarget {
  std::filesystem::path path;  // through symbolic links (a link to a report is kept; the directory it names goes)
  bool exists = false;
  mode_t mode = 0;             // the existing directory's
};
ReportTarget report_target(const std::filesystem::path& requested,
                           const std::vector<std::string>& replaceable_extensions,
                           const std::vector<std::string>& own_names);

}  // namespace dtes::io::detail
