// The spool of sweep_stream.hpp: a row is its layout id (which columns, in which order) then its cells, each a
// 32-bit length and the bytes, in a temporary file opened and unlinked at once.
#include "sweep_stream.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "dtes/io_error.hpp"
#include "dtes/progress.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli::detail {

namespace {

[[noreturn]] void spool_failed(const char* what, int err) {
  throw IoError(fmt::format("the sweep's row spool (a temporary file in {}): {}: {}",
                            std::filesystem::temp_directory_path().string(), what, std::strerror(err)));
}

void put(std::FILE* f, const void* p, std::size_t n) {
  if (n && std::fwrite(p, 1, n, f) != n) spool_failed("write failed", errno);
}
void get(std::FILE* f, void* p, std::size_t n) {
  if (n && std::fread(p, 1, n, f) != n) spool_failed("read failed", std::ferror(f) ? errno : EIO);
}

}  // namespace

SweepSpool::SweepSpool(const std::vector<std::string>& first) {
  std::string name = (std::filesystem::temp_directory_path() / "dtes-sweep-rows.XXXXXX").string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) spool_failed("cannot create it", errno);
  ::unlink(name.c_str());
  file_ = ::fdopen(fd, "w+b");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    spool_failed("cannot open it", err);
  }
  for (const auto& c : first)
    if (column_index_.emplace(c, columns_.size()).second) columns_.push_back(c);
}

SweepSpool::~SweepSpool() {
  if (file_) std::fclose(file_);
}

void SweepSpool::add(const SweepRow& row) {
  std::vector<std::size_t> layout;
  std::vector<const std::string*> cells;
  std::vector<bool> taken(columns_.size(), false);
  for (const auto& [key, value] : row) {
    auto [it, fresh] = column_index_.emplace(key, columns_.size());
    if (fresh) {
      columns_.push_back(key);
      taken.push_back(false);
    }
    if (taken[it->second]) continue;  // assemble() keeps a row's first cell of a column
    taken[it->second] = true;
    layout.push_back(it->second);
    cells.push_back(&value);
  }
  auto [it, fresh] = layout_id_.emplace(layout, static_cast<std::uint32_t>(layouts_.size()));
  if (fresh) layouts_.push_back(layout);
  put(file_, &it->second, sizeof(std::uint32_t));
  for (const std::string* c : cells) {
    const auto n = static_cast<std::uint32_t>(c->size());
    put(file_, &n, sizeof n);
    put(file_, c->data(), c->size());
  }
  ++rows_;
}

void SweepSpool::for_each_row(const std::function<void(const std::vector<std::string>&)>& f) const {
  if (std::fflush(file_) != 0) spool_failed("write failed", errno);
  std::rewind(file_);
  std::vector<std::string> row(columns_.size());
  for (std::size_t r = 0; r < rows_; ++r) {
    std::uint32_t id = 0;
    get(file_, &id, sizeof id);
    if (id >= layouts_.size()) spool_failed("read back damaged", EIO);
    std::fill(row.begin(), row.end(), std::string());
    for (std::size_t column : layouts_[id]) {
      std::uint32_t n = 0;
      get(file_, &n, sizeof n);
      row[column].resize(n);
      get(file_, row[column].data(), n);
    }
    f(row);
  }
  std::fseek(file_, 0, SEEK_END);  // more rows may follow
}

void SweepSpool::write_csv(SweepTable header, const std::function<void(std::string_view)>& write) const {
  header.columns = columns_;
  header.rows.clear();
  Fnv1a64 hash;
  auto emit = [&](const std::string& text) {
    hash.add(text);
    write(text);
  };
  emit(csv_head(header));
  std::string line;
  Progress writing("sweep: writing the CSV", rows_);
  for_each_row([&](const std::vector<std::string>& r) {
    writing.advance();
    line.clear();
    for (std::size_t i = 0; i < r.size(); ++i) line += (i ? "," : "") + csv_cell(r[i]);
    line += "\n";
    emit(line);
  });
  // The same "# end" line to_csv writes (merge verifies it).
  if (!header.fingerprint.empty()) write(fmt::format("# end rows={} fnv1a64={}\n", rows_, hash.hex()));
}

SweepTable SweepSpool::table(SweepTable header) const {
  header.columns = columns_;
  header.rows.clear();
  header.rows.reserve(rows_);
  for_each_row([&](const std::vector<std::string>& r) { header.rows.push_back(r); });
  return header;
}

}  // namespace dtes::cli::detail
