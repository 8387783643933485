#pragma once
// Private to libdtes: the registry of live temporary files and staging directories that a SIGINT/SIGTERM/SIGHUP handler
// removes before the signal takes its default course (io_cleanup.cpp).
#include <filesystem>

namespace dtes::io::cleanup {

// file: unlinked; tree: removed with its content; created_directory: a directory the run made (a missing parent of an
// output), removed after every file and tree, deepest first, and only if empty.
enum class Kind { file, tree, created_directory };

// Registers an absolute path for removal on SIGINT/SIGTERM/SIGHUP (installs the handler on first use, unless the signal
// is ignored). Returns a slot for release(), or -1 if the fixed-size registry is full (the path then simply is not
// cleaned up on a signal; the normal error paths still remove it).
int hold(const std::filesystem::path& path, Kind kind);
void release(int slot);  // no-op for -1

}  // namespace dtes::io::cleanup
