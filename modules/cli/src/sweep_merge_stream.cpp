// `dtes merge` by streaming (issue #28 item 9: a legitimate 288 MB shard was refused, then held at 14 bytes a CSV
// byte): each shard is read twice, a line at a time, and nothing but its header, a bit per grid point and the column
// layout is held. Pass 1 reads every shard through the same checks as parse_sweep_csv (lines, columns, numbers,
// point indices) and merge() (the same sweep, every shard once, every point of its shard exactly once, rows in point
// order as dtes writes them), following each "# end" checksum. Pass 2 reads the shards side by side in point order,
// checks every swept and sampled value against the grid, and writes the joined CSV (and a dispersion's summary) aside;
// a checksum mismatch is reported last, as merge() does, and nothing is put in place unless everything passed.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <memory>
#include <optional>

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/io_error.hpp"
#include "dtes/progress.hpp"
#include "sweep_grid.hpp"
#include "sweep_merge.hpp"

namespace dtes::cli {

using namespace detail;

namespace {

std::uint64_t point_of(const std::string& cell) {  // of a cell ShardLineReader accepted: a plain integer
  std::uint64_t v = 0;
  parse_count(cell, UINT64_MAX, v);
  return v;
}

// A shard opened for reading a line at a time; an unreadable file is an InputError naming it.
struct ShardFile {
  std::string name;
  std::ifstream in;
  ShardLineReader reader;
  explicit ShardFile(const std::string& file) : name(file), reader(file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw InputError(fmt::format("{}: not a regular file (a shard is read twice)", file));
    in.open(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open", file));
  }
  // The next row (its cells), or null at the end of the file.
  const std::vector<std::string>* next_row() {
    for (std::string line; std::getline(in, line);)
      if (const auto* row = reader.line(line, !in.eof())) return row;
    if (in.bad()) throw IoError(fmt::format("{}: read failed", name));
    return nullptr;
  }
};

// What pass 1 learnt of one shard: its header, and for each of its columns the first point where it has a value.
struct ShardScan {
  SweepTable header;
  std::vector<std::size_t> first_point;  // SIZE_MAX: never
};

// `on_header` checks the shard's header (the same sweep, not given twice) before its rows are.
ShardScan scan(const std::string& file, std::vector<bool>& have,
               const std::function<void(const SweepTable&)>& on_header, Progress& progress) {
  ShardFile f(file);
  ShardScan s;
  std::optional<std::uint64_t> last;
  std::uint64_t bytes = 0;
  io::InputRead read{file, 0, 0, true, 0, ""};
  Fnv1a64 content;
  for (std::string line; std::getline(f.in, line);) {
    const bool ended = !f.in.eof();
    bytes += line.size() + ended;
    content.add(line);
    if (ended) content.add("\n");
    const auto* row = f.reader.line(line, ended);
    if (!row) continue;
    const SweepTable& h = f.reader.table();
    if (s.first_point.empty()) {  // the first row: the header is complete
      on_header(h);
      s.first_point.assign(h.columns.size(), SIZE_MAX);
    }
    const std::uint64_t p = point_of((*row)[0]);
    check_point_of_shard(p, h, have.size(), have, file, f.reader.lineno());
    if (last && p < *last)
      throw_file_error(file, f.reader.lineno(), fmt::format("point {} after point {}: the rows are not in point order "
                                                            "(dtes writes them in order)", p, *last));
    last = p;
    for (std::size_t c = 0; c < row->size(); ++c)
      if (!(*row)[c].empty() && s.first_point[c] == SIZE_MAX) s.first_point[c] = p;
    progress.advance();
  }
  if (f.in.bad()) throw IoError(fmt::format("{}: read failed", file));
  f.reader.finish();
  s.header = f.reader.table();
  if (s.first_point.empty()) {
    on_header(s.header);
    s.first_point.assign(s.header.columns.size(), SIZE_MAX);
  }
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0) read = {file, st.st_dev, st.st_ino, true, bytes, content.hex()};
  io::note_input_read(read);  // so an output onto a shard is refused
  return s;
}

// The joined table's columns: assemble()'s union in order of first appearance by point (a column first seen in
// point p comes in p's shard's order), the input columns first; each shard's column -> its place (SIZE_MAX: none).
std::vector<std::string> merged_columns(const std::vector<ShardScan>& scans, const std::vector<std::string>& inputs,
                                        std::vector<std::vector<std::size_t>>& place) {
  std::vector<std::string> columns = inputs;
  std::map<std::string, std::pair<std::size_t, std::size_t>> first_seen;  // name -> (point, column in its shard)
  for (const auto& s : scans)
    for (std::size_t c = 0; c < s.header.columns.size(); ++c)
      if (s.first_point[c] != SIZE_MAX) {
        auto key = std::pair{s.first_point[c], c};
        auto [it, fresh] = first_seen.emplace(s.header.columns[c], key);
        if (!fresh && key < it->second) it->second = key;
      }
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::string>> order;
  for (const auto& [name, key] : first_seen)
    if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) order.push_back({key, name});
  std::sort(order.begin(), order.end());
  for (const auto& o : order) columns.push_back(o.second);
  for (const auto& s : scans) {
    place.emplace_back();
    for (std::size_t c = 0; c < s.header.columns.size(); ++c) {
      const auto it = std::find(columns.begin(), columns.end(), s.header.columns[c]);
      place.back().push_back(s.first_point[c] == SIZE_MAX || it == columns.end() ? SIZE_MAX
                                                                                 : static_cast<std::size_t>(it - columns.begin()));
    }
  }
  return columns;
}

// The shards side by side need one descriptor each: the soft limit raised to the hard one when that is needed.
bool can_open_at_once(std::size_t files) {
  rlimit r{};
  if (::getrlimit(RLIMIT_NOFILE, &r) != 0) return files < 200;
  const rlim_t need = files + 64;
  if (r.rlim_cur != RLIM_INFINITY && r.rlim_cur < need && (r.rlim_max == RLIM_INFINITY || r.rlim_max >= need)) {
    r.rlim_cur = need;
    ::setrlimit(RLIMIT_NOFILE, &r);
    ::getrlimit(RLIMIT_NOFILE, &r);
  }
  return r.rlim_cur == RLIM_INFINITY || r.rlim_cur >= need;
}

// Pass 2: the shards side by side in point order (point p is the next row of shard p % N + 1), each swept and
// sampled value checked against the grid, the joined rows written through `write` and summarised.
void join_rows(const std::vector<std::string>& files, const std::vector<std::size_t>& of_k,
               const std::vector<std::vector<std::size_t>>& place, const SweepLayout& layout, const SweepTable& merged,
               const std::vector<ShardScan>& scans, const io::PendingFile::ChunkWriter& write,
               DispersionSummaryBuilder* summary) {
  std::vector<std::unique_ptr<ShardFile>> open;
  for (const auto& f : files) open.push_back(std::make_unique<ShardFile>(f));
  const SamplePlan plan(layout.design);
  const std::size_t n = merged.columns.size();
  Fnv1a64 hash;
  auto emit = [&](const std::string& text) {
    hash.add(text);
    write(text);
  };
  emit(csv_head(merged));
  Progress joining("merge: joining the shards", merged.grid_points);
  std::vector<std::string> cells(n);
  std::string line;
  for (std::size_t p = 0; p < merged.grid_points; ++p) {
    const std::size_t s = of_k[p % scans[0].header.shard_count + 1];  // (merged is shard 1/1)
    ShardFile& f = *open[s];
    const auto* row = f.next_row();
    if (!row || point_of((*row)[0]) != p)
      throw InputError(f.name, "", "changed while it was being merged (read again, its rows differ)");
    const std::vector<std::string> expected = expected_inputs(p, layout, plan);
    for (std::size_t k = 0; k < expected.size(); ++k)
      if ((*row)[k + 1] != expected[k])
        throw_file_error(f.name, f.reader.lineno(), fmt::format("{} = {}, but point {} of the sweep has {} (edited?)",
                                                                merged.columns[k + 1], (*row)[k + 1], p, expected[k]));
    std::fill(cells.begin(), cells.end(), std::string());
    for (std::size_t c = 0; c < row->size(); ++c)
      if (!(*row)[c].empty() && place[s][c] != SIZE_MAX) cells[place[s][c]] = (*row)[c];
    line.clear();
    for (std::size_t i = 0; i < n; ++i) line += (i ? "," : "") + csv_cell(cells[i]);
    line += "\n";
    emit(line);
    if (summary) summary->add(cells);
    joining.advance();
  }
  // Last, so that a more telling refusal above comes first: every shard as dtes wrote it, no cell edited.
  for (std::size_t s = 0; s < scans.size(); ++s)
    if (!scans[s].header.integrity_problem.empty()) throw InputError(files[s], "", scans[s].header.integrity_problem);
  write(fmt::format("# end rows={} fnv1a64={}\n", merged.grid_points, hash.hex()));
}

int merge_pass_two(const std::vector<std::string>& files, const std::vector<std::size_t>& of_k,
                   const std::vector<std::vector<std::size_t>>& place, const SweepLayout& layout,
                   const SweepTable& merged, const std::vector<ShardScan>& scans, const std::string& out_file,
                   const std::optional<std::filesystem::path>& summary_path, bool quiet, std::ostream& out) {
  const bool dispersion = merged.samples > 0 && summary_path;
  std::optional<DispersionSummaryBuilder> builder;
  if (dispersion) builder.emplace(merged);
  std::error_code ec;
  const bool device = std::filesystem::exists(out_file, ec) && !std::filesystem::is_regular_file(out_file, ec);
  // A device is written at commit (no temporary beside it): every check runs first, writing nothing.
  if (device) join_rows(files, of_k, place, layout, merged, scans, [](std::string_view) {}, nullptr);
  io::PendingFile csv(out_file, [&](const io::PendingFile::ChunkWriter& write) {
    join_rows(files, of_k, place, layout, merged, scans, write, builder ? &*builder : nullptr);
  });
  // A dispersion's summary comes from the joined rows: the same bytes the single run writes beside its CSV. Both
  // files are written aside and put in place together.
  std::optional<io::PendingFile> summary;
  if (builder) summary.emplace(*summary_path, builder->finish().dump(1) + "\n");
  csv.commit();
  if (summary) summary->commit();
  if (!quiet) out << fmt::format("merged {} shards into {}\n", files.size(), io::describe_output(out_file));
  return 0;
}

}  // namespace

// The in-memory merge (sweep_merge.cpp) for what the streaming one cannot read twice or open at once.
int merge_files_in_memory(const std::vector<std::string>& shard_files, const std::string& out_file, bool quiet,
                          std::ostream& out);

int merge_files(const std::vector<std::string>& shard_files, const std::string& out_file, bool quiet,
                std::ostream& out) {
  for (const auto& f : shard_files) {
    struct stat st {};
    if (::stat(f.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      return merge_files_in_memory(shard_files, out_file, quiet, out);  // a pipe or device: read once, whole
  }
  if (!can_open_at_once(shard_files.size())) return merge_files_in_memory(shard_files, out_file, quiet, out);
  // Pass 1: the first shard's header gives the grid; every shard is checked against it, row by row.
  std::vector<ShardScan> scans;
  std::vector<bool> have;
  SweepLayout layout;
  std::vector<std::string> inputs;
  std::optional<Progress> reading;
  {
    // The grid size from the first shard's header alone (a first pass over its header lines).
    ShardFile head(shard_files[0]);
    for (std::string line; !head.reader.table().columns.size() && std::getline(head.in, line);)
      (void)head.reader.line(line, !head.in.eof());
    if (head.reader.table().columns.empty()) head.reader.finish();  // refuses the headless file
    layout = sweep_layout(head.reader.table(), shard_files[0]);
    inputs = input_columns(layout.axes, layout.design.inputs);
    have.assign(head.reader.table().grid_points, false);
    reading.emplace("merge: checking the shards", head.reader.table().grid_points);
  }
  std::optional<SweepTable> first_header;
  std::vector<std::size_t> of_k;  // K -> position in shard_files
  for (std::size_t s = 0; s < shard_files.size(); ++s)
    scans.push_back(scan(shard_files[s], have, [&](const SweepTable& h) {
      if (!first_header) first_header = h, of_k.assign(h.shard_count + 1, SIZE_MAX);
      check_same_sweep(h, *first_header, shard_files[s], shard_files[0], inputs);
      auto& slot = of_k[h.shard_index];
      if (slot != SIZE_MAX)
        throw InputError(shard_files[s], "", fmt::format("shard {}/{} is given twice (also {})", h.shard_index,
                                                         h.shard_count, shard_files[slot]));
      slot = s;
    }, *reading));
  reading.reset();
  const SweepTable& first = scans[0].header;
  std::string missing;
  for (unsigned k = 1; k <= first.shard_count; ++k)
    if (of_k[k] == SIZE_MAX) missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", k, first.shard_count);
  if (!missing.empty()) throw InputError(fmt::format("merge: shard {} missing (every shard 1..N must be given)", missing));
  for (std::size_t p = 0; p < first.grid_points; ++p)
    if (!have[p]) {
      const unsigned k = static_cast<unsigned>(p % first.shard_count) + 1;
      throw InputError(shard_files[of_k[k]], "", fmt::format("point {} of shard {}/{} is missing (the file is cut "
                                                             "short?)", p, k, first.shard_count));
    }
  have = {};
  std::vector<io::NamedPath> outputs{{"OUT", out_file}};
  const auto summary_path = summary_path_for(out_file);
  if (summary_path && first.samples > 0) outputs.push_back({"the summary beside OUT", *summary_path});
  io::check_outputs_distinct(outputs);  // the shards are inputs read
  std::vector<std::vector<std::size_t>> place;
  SweepTable merged = first;
  merged.columns = merged_columns(scans, inputs, place);
  merged.shard_index = merged.shard_count = 1;
  merged.integrity_problem.clear();
  return merge_pass_two(shard_files, of_k, place, layout, merged, scans, out_file, summary_path, quiet, out);
}

}  // namespace dtes::cli
