#pragma once
// File helpers at the edge: outputs that never destroy what they land on (atomic files, whole report directories
// swapped in at once, temporary files removed on SIGINT/SIGTERM/SIGHUP), bounded input reads, and a reader for numeric text
// tables (CSV with header, or whitespace tables with '#' comments and Fortran exponents) that reports errors as
// FILE:LINE.
//
// Errors: dtes::InputError (CLI exit code 2) when the request is wrong — an empty name, a directory where a file is
// expected, a missing or unwritable directory, a file too large; dtes::IoError (io_error.hpp, CLI exit code 3) when
// the system fails a sound request — disk full (ENOSPC), quota (EDQUOT), file too large for the file system (EFBIG),
// device I/O error (EIO). Both messages name the file and carry strerror(errno) of the call that failed.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

namespace dtes::io {

// Write `content` to `path` so that no reader ever sees a half-written file:
//  * regular file or new name: a temporary ".NAME.XXXXXX.tmp" in the same directory, fsync, rename over the target
//    (the old file keeps its permissions; the temporary is removed on failure and on SIGINT/SIGTERM/SIGHUP);
//  * a symbolic link: the link is kept and the file it points to is replaced as above (a dangling link's target
//    is created);
//  * a device, FIFO or socket (/dev/null, /dev/full, a named pipe), or a /proc file-descriptor link (/dev/stdout,
//    /proc/self/fd/N; a regular file behind it is appended to): written directly, no rename;
//  * an empty name or a directory: InputError saying so.
// Missing parent directories are created, as a report directory's are (StagedDirectory), and removed again when
// the file is not committed or a signal stops the run (a failed or stopped run leaves no empty directories behind;
// a directory that existed before is never removed).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Two-phase form of write_file_atomic, for commands with several outputs that must all succeed or all be left as
// they were: the constructor does all the writing (temporary file fsynced next to the target; a device target is
// only checked), commit() renames it into place (a device is written then). Destroyed without commit(): the
// temporary file is removed and the target is untouched.
// A missing parent directory an output created, and its signal-cleanup registration: removed again (if empty) when
// the output is not committed, and on SIGINT/SIGTERM/SIGHUP (deepest first), so a stopped run leaves none behind.
struct CreatedDirectory {
  std::filesystem::path path;
  int slot = -1;
};

class PendingFile {
 public:
  PendingFile(const std::filesystem::path& target, std::string content);
  // The same for content too large to hold (a sweep's CSV, a merge): `produce` hands the text to the writer it is
  // given, chunk by chunk. It is called once: in the constructor for a file, in commit() for a device.
  using ChunkWriter = std::function<void(std::string_view)>;
  PendingFile(const std::filesystem::path& target, std::function<void(const ChunkWriter&)> produce);
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;
  ~PendingFile();
  void commit();

 private:
  std::filesystem::path requested_, target_, temp_;
  std::function<void(const ChunkWriter&)> produce_;  // kept only for direct (device) targets
  std::vector<CreatedDirectory> created_parents_;  // removed again (if empty) when not committed
  unsigned direct_mode_ = 0;
  bool direct_ = false, committed_ = false;
  int slot_ = -1;        // signal-cleanup registration of temp_
};

// A whole output directory (a report) built aside and swapped in at once. The constructor creates an empty
// staging directory ".NAME.staging-PID-XXXXXX" next to `target` (creating missing parents; stages of processes
// that no longer exist, left by a SIGKILL, are removed first); write everything into
// path(); commit() exchanges it with the old directory atomically (renameat2 RENAME_EXCHANGE; on file systems
// without it: old renamed aside, new renamed in, old removed), so a reader sees the old report whole or the new one
// whole, and files of the old report that the new one does not write are gone. Destroyed without commit() (an
// exception, a full disk) or on SIGINT/SIGTERM/SIGHUP: the staging directory is removed and the old report is untouched.
// InputError from the constructor when `target` is empty, an existing non-directory, the current directory or one
// of its ancestors, or — if `replaceable_extensions` is not empty — an existing directory that is not a report: it
// may hold only regular files with one of those extensions, at the top NAME.ext beside a NAME.md (the report's
// own) or with the stem of a name in `own_names` (manifest, grid.csv, …), and the subdirectories in `own_names`
// (figures/, …) one level deep (so `--out ~` never wipes a home directory, nor `--out notes/` the notes in it).
class StagedDirectory {
 public:
  explicit StagedDirectory(const std::filesystem::path& target, std::vector<std::string> replaceable_extensions = {},
                           std::vector<std::string> own_names = {"figures", "manifest"});
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  ~StagedDirectory();
  const std::filesystem::path& path() const { return stage_; }
  // `file` if it lies outside the target directory, else the same place inside the staging directory (for an
  // output the user put inside the report directory, e.g. sweep --out R/trade.csv --report R).
  std::filesystem::path staged(const std::filesystem::path& file) const;
  void commit();

 private:
  void abandon() noexcept;
  std::filesystem::path requested_, target_, stage_;
  std::vector<CreatedDirectory> created_parents_;  // removed again (if empty) when not committed
  bool committed_ = false;
  int slot_ = -1;
};
// What StagedDirectory(target, replaceable_extensions, own_names) would refuse, refused now (the same InputError)
// and nothing created: for a command that runs long before it writes its report directory.
void check_report_directory(const std::filesystem::path& target,
                            const std::vector<std::string>& replaceable_extensions = {},
                            const std::vector<std::string>& own_names = {"figures", "manifest"});

// A scratch file in $TMPDIR (std::filesystem::temp_directory_path(): TMPDIR, else the system default), created
// empty with a unique name "PREFIX.XXXXXX"; removed on destruction and on SIGINT/SIGTERM/SIGHUP. InputError if the
// temporary directory is unusable.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& prefix);
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int slot_ = -1;
};

// Largest mission or table file read (a guard against /dev/zero or a wrong multi-gigabyte file, not a format limit).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;  // 256 MiB

// The file's text, a leading UTF-8 byte-order mark removed. InputError for an empty name, a missing or unreadable
// file, a directory ("is a directory"), more than max_bytes (devices and pipes are read up to the bound);
// IoError for a device read error (EIO).
// Every file read_file reads is recorded (inputs_read()): the run's inputs by content, for the sweep fingerprint,
// `--json` "inputs_read" and the refusal of an output that lands on an input.
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxInputFileBytes);
// read_file for a scratch file the program wrote itself (a figure read back): not recorded as an input.
std::string read_scratch_file(const std::filesystem::path& path);

// A file this process read through read_file: the name it was opened by, its identity (st_dev, st_ino) and its
// content as a 64-bit FNV-1a hash (catches an edited or different table; not a defence against a forger).
struct InputRead {
  std::string file;
  std::uint64_t device = 0, inode = 0;
  bool regular = false;   // a regular file (devices and pipes have no stable identity)
  std::size_t bytes = 0;
  std::string fnv1a64;    // 16 hex digits
};
std::vector<InputRead> inputs_read();  // in order of first read; one entry per name and content
void forget_inputs_read();             // a fresh list (each in-process run of the CLI starts with one)
// The inputs read while it exists, on any thread (read_file, note_input_read), one entry per name and content as
// inputs_read(), whatever the process's list already held: the inputs of one call in a process that makes many
// calls and keeps one list (the Python module). Calls running at once on other threads add theirs too.
class InputsReadDuring {
 public:
  InputsReadDuring();
  InputsReadDuring(const InputsReadDuring&) = delete;
  InputsReadDuring& operator=(const InputsReadDuring&) = delete;
  ~InputsReadDuring();
  std::vector<InputRead> reads() const;

 private:
  friend void note_input_read(const InputRead& read);
  std::vector<InputRead> reads_;  // under the inputs' lock
};
// For caches of parsed files: the record of the latest read of `file` (to keep with the parsed value), and the same
// record noted again when the cached value is used instead of reading the file (so a run's list is whole).
std::optional<InputRead> last_read_of(const std::string& file);
void note_input_read(const InputRead& read);
std::string fnv1a64_hex(std::string_view bytes);

// An output or input for check_outputs_distinct: what it is to the user ("--out", "the mission") and its name.
struct NamedPath {
  std::string role;
  std::filesystem::path path;
  bool directory = false;  // an output directory (a report): no input may lie inside it
};
// Refuses (InputError naming both) before anything is computed: an output that is an input (the same file by
// st_dev/st_ino, through any symlink or hard link) or holds one inside it (a report directory), and two outputs
// that are one file (by identity when it exists, by canonical name when it does not). Devices, FIFOs and /proc fd
// links (/dev/null, /dev/stdout) may repeat. `inputs` adds to inputs_read(), or to `reads` (one call's,
// InputsReadDuring) given instead of the process's list.
void check_outputs_distinct(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs = {});
void check_outputs_distinct(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs,
                            const std::vector<InputRead>& reads);
// Where an output lands: the final target of a symbolic link (as write_file_atomic replaces it), else `path`.
std::filesystem::path output_target(const std::filesystem::path& path);
// Physical memory of the machine in bytes (sysconf), 0 if unknown: the bound of work that holds its data in memory.
double physical_memory_bytes();

// The name to say an output was written to: "PATH", or "TARGET (through the link PATH)" for a symbolic link.
std::string describe_output(const std::filesystem::path& path);
void create_directories(const std::filesystem::path& dir);  // InputError naming the directory on failure

struct NumericTable {
  std::string file;
  std::vector<std::string> columns;        // header names (CSV) or empty for headerless whitespace tables
  std::size_t header_line = 0;             // 1-based line of the header (CSV)
  std::vector<std::vector<double>> rows;   // all rows, same width
  std::vector<std::size_t> line_of_row;    // 1-based source line of each row, for messages
  std::size_t column_index(const std::string& name) const;  // InputError naming file and the columns it has
  std::vector<double> column(std::size_t index) const;
};

// A data table shipped with a module, by module-qualified name ("lifetime/atmosphere_vallado_exponential.csv" is
// modules/lifetime/data/atmosphere_vallado_exponential.csv in the sources). Looked up in $DTES_DATA_DIR/NAME if that
// variable is set, else in the share/dtes/ directory nearest above the running executable (or shared library):
// installed, <prefix>/share/dtes/<module>/ (so a moved install still works); in a build tree, build/share/dtes/
// <module>, which CMake links to the source tree's modules/<module>/data. InputError naming what was looked for if
// the file is missing.
std::filesystem::path data_file(const std::string& name);

// Whether PATH names something that exists; false also where it cannot be asked (a name longer than the system
// allows, a directory without search permission), which std::filesystem::exists reports by throwing: the caller
// then opens it and says why that fails, with the name.
bool path_exists(const std::filesystem::path& path);

// Parse a number allowing Fortran exponents ("1.0D-03", "0.9026E-08"); false if the whole token is not a number.
bool parse_number(std::string token, double& out);

// One CSV line split at commas, each cell trimmed of blanks ("a, b," -> {"a", "b", ""}). No quoting.
std::vector<std::string> split_csv_line(const std::string& line);

// CSV: '#' comment lines, first other line a header, then numeric rows separated by ','.
// Both table parsers skip a leading UTF-8 BOM, reject text with control bytes (NUL, ...) as "not a text table", and
// quote an offending cell or header only when it looks like a number or a column name (a file that is not a table
// is never echoed into the message).
NumericTable read_csv_table(const std::filesystem::path& path);
NumericTable parse_csv_table(const std::string& text, const std::string& name);
// Whitespace table: '#' or '!' comment lines, numeric rows separated by blanks.
NumericTable parse_whitespace_table(const std::string& text, const std::string& name);

}  // namespace dtes::io
