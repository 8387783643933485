#pragma once
// What the /debris flux-source fields mean: the doc strings the flux parsers register where they read each field
// (JsonObject's trailing Doc, dtes/schema_doc.hpp). `dtes help schema`, the README tables and
// schema/dtes-mission.schema.json are generated from them.
#include "dtes/schema_doc.hpp"

namespace dtes::debris::doc {

inline const Doc flux{"flux sources, summed: one source object or a list; `kind` selects the rest", "required",
                      "an object or an array of objects"};
inline const Doc alternative{"the second environment, flux sources as `flux` (e.g. an ORDEM table beside a MASTER "
                             "spectrum)", "required with `spread`", "an object or an array of objects"};
inline const Doc kind{"table (a file or inline), master (an ESA MASTER-8 .dia spectrum), kessler (NASA-90/91 debris), "
                      "grun (Grün 1985 meteoroids)"};
// table
inline const Doc source{"the population it belongs to"};
inline const Doc geometry{"what the flux is per unit of (never guessed)"};
inline const Doc quantity{"F(≥d), or the flux in [d_i, d_i+1) with the last row the open top bin (MASTER: "
                          "`differential`, else what the header says)"};
inline const Doc file{"path; relative paths resolve against the mission's directory; a bare name not found there is "
                      "looked up in the shipped tables", "table: one of file/inline; master: required"};
inline const Doc format{"CSV (`#` comments, a header line) or whitespace (MASTER / ORDEM exports: `#` or `!` comments, "
                        "Fortran exponents)", "required with `file`"};
inline const Doc diameter_column{"header name (CSV) or 1-based number", "CSV \"diameter_m\", whitespace 1",
                                 "a string or an integer ≥ 1"};
inline const Doc flux_column{"header name (CSV) or 1-based number (one source per ORDEM material-class column)",
                             "CSV \"flux_m2_yr\", whitespace 2", "a string or an integer ≥ 1"};
inline const Doc upper_edge_column{"range bins (ORDEM-style): row i is the flux in [lower_i, upper_i), bins contiguous",
                                   "none", "a string or an integer ≥ 1"};
inline const Doc diameter_unit{"unit of the file's diameter column (flux always m⁻² yr⁻¹)"};
inline const Doc inline_table{"the table in the JSON", "one of file/inline"};
inline const Doc inline_diameter_m{"diameters, > 0 and strictly increasing"};
inline const Doc inline_flux_m2_yr{"fluxes, > 0 (cumulative: non-increasing)"};
inline const Doc label{"name in the report", "the file name, or the model's name"};
// master
inline const Doc sources{"the MASTER columns to sum (case-insensitive; the total with any of its sources is counted "
                         "twice: an error)", "every column between the diameter and the total"};
inline const Doc meteoroid_sources{"columns of population meteoroid (the others are debris)",
                                   "columns whose name starts with MET"};
inline const Doc uncertainty{"read the companion 1-σ file FILE.sigm (checked row by row)", "false (true with `sigma_file`)"};
inline const Doc sigma_file{"another name for the 1-σ file", "FILE.sigm"};
// kessler
inline const Doc year{"decimal year"};
inline const Doc f107_sfu{"13-month smoothed F10.7 of year t−1"};
inline const Doc inclination_deg{"Ψ(i)'s inclination", "/orbit/inclination_deg"};
inline const Doc psi{"Ψ, instead of Ψ(i) from the unconfirmed table", "Ψ(i)"};
inline const Doc table_min_diameter_m{"smallest diameter of the model's tabulation"};
inline const Doc table_max_diameter_m{"largest diameter of the model's tabulation (Grün: ≈ 1 g at 2.5 g/cm³)"};
inline const Doc points_per_decade{"tabulation points per decade of diameter"};
// grun
inline const Doc particle_density_kg_m3{"meteoroid density (mass to diameter)"};
inline const Doc earth_focusing{"gravitational focusing by the Earth"};
inline const Doc earth_shielding{"shielding by the Earth's body"};
inline const Doc v_infinity_m_s{"meteoroid speed far from the Earth"};

}  // namespace dtes::debris::doc
