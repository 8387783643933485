#pragma once
// ESA MASTER-8 size spectra as users export them (MODEL.md §16 "MASTER spectra"): `*.dia` text files with '#'
// comment lines (the run description and, last before the data, the column names), then whitespace-separated rows:
// object diameter [m] first, one flux column per source (explosion and collision fragments, launch/mission-related
// objects, NaK droplets, SRM slag and dust, ejecta, MLI, paint flakes, meteoroids, ...), the total flux
// [m⁻² yr⁻¹] last. The companion `*.dia.sigm` has the same layout and holds the 1-σ uncertainty of each value.
// Whether the spectrum is differential (flux per size bin) or cumulative (flux of particles ≥ d) is said in the
// header; when it is not, the user states it. Fortran exponents (`D`) are read as `E`.
#include <optional>
#include <string>
#include <vector>

#include "dtes/io.hpp"

namespace dtes::debris {

enum class SpectrumQuantity { cumulative, differential };

struct MasterSpectrum {
  std::string file;
  std::vector<std::string> columns;      // names from the header: diameter first, total last
  std::size_t columns_line = 0;          // 1-based line of the column names
  std::optional<SpectrumQuantity> quantity;  // what the header says; nullopt when it says neither
  std::size_t quantity_line = 0;         // line that said it
  io::NumericTable table;                // rows as read (every row as wide as the column names)
  // Index of a column by its header name (case-insensitive); InputError naming file:line of the column names and
  // the names the file has when there is none.
  std::size_t column(const std::string& name) const;
  std::vector<std::string> source_columns() const;  // every column between the diameter and the total
};

// Reads the text of a MASTER spectrum. InputError "FILE:LINE: ..." when no comment line names as many columns as
// the rows have (or a row is wider or narrower than the names: a missing column), when fewer than three columns
// (diameter, one source, total), on a non-number, and when diameters are not positive and strictly increasing.
MasterSpectrum parse_master_spectrum(const std::string& text, const std::string& name);

// Whether two MASTER column names are the same column: MASTER's names are compared without regard to case.
bool same_master_column(const std::string& a, const std::string& b);

// The companion uncertainty file of `dia_path`: the same name with ".sigm" appended (MASTER's convention).
std::string master_sigma_path(const std::string& dia_path);

// A .sigm must match its spectrum: the same columns (names) and the same diameters, row by row. InputError naming
// the .sigm's file:line at the first difference.
void check_sigma_matches(const MasterSpectrum& spectrum, const MasterSpectrum& sigma);

}  // namespace dtes::debris
