#pragma once
// What the /debris flux-source fields mean that more than one kind reads: the doc strings the flux parsers register
// where they read each field (JsonObject's trailing Doc, dtes/schema_doc.hpp); a kind's own keys are documented in
// its src/fluxes/<kind>.cpp. `dtes help schema`, the README tables and schema/dtes-mission.schema.json are generated
// from them.
#include "dtes/schema_doc.hpp"

namespace dtes::debris::doc {

inline const Doc flux{"flux sources, summed: one source object or a list; `kind` selects the rest", "required",
                      "an object or an array of objects"};
inline const Doc alternative{"the second environment, flux sources as `flux` (e.g. an ORDEM table beside a MASTER "
                             "spectrum)", "required with `spread`", "an object or an array of objects"};
inline const Doc geometry{"what the flux is per unit of (never guessed)"};
inline const Doc quantity{"F(≥d), or the flux in [d_i, d_i+1) with the last row the open top bin (MASTER: "
                          "`differential`, else what the header says)"};
inline const Doc file{"path; relative paths resolve against the mission's directory; a bare name not found there is "
                      "looked up in the shipped tables", "table: one of file/inline; master: required"};
inline const Doc label{"name in the report", "the file name, or the model's name"};
// analytic models (their tabulation grid)
inline const Doc table_min_diameter_m{"smallest diameter of the model's tabulation"};
inline const Doc table_max_diameter_m{"largest diameter of the model's tabulation (Grün: ≈ 1 g at 2.5 g/cm³)"};
inline const Doc points_per_decade{"tabulation points per decade of diameter"};

}  // namespace dtes::debris::doc
