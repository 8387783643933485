#pragma once
// What a parser says about a field where it reads it (issue #23 item 1): the doc string, and the type and numeric
// limits the describe mode records (dtes/schema_record.hpp). Included by the JSON reader; the recorder itself is not.
#include <optional>
#include <string>

namespace dtes {

// What a field means, said where it is read: `o.number_or("lethal_ratio", 1.0 / 3, bound, Doc{"k_c: ..."})`.
struct Doc {
  std::string meaning;
  // The default or requirement in words when the reader cannot tell it from the accessor: "required unless from
  // `material`", "3 × `diameter_m`". Empty: said from the accessor (its fallback, or required/optional).
  std::string presence = {};
  // The type in words when the accessor cannot say it (a raw value: "a number > 0 or \"from_mu\""). Empty: from
  // the accessor and its bound.
  std::string type = {};
};

enum class FieldType { number, integer, boolean, string, choice, numbers, strings, object, any };

// Numeric limits of a bound for the JSON Schema (Bound carries them beside its predicate).
struct NumericLimits {
  std::optional<double> minimum, maximum;
  bool exclusive_minimum = false, exclusive_maximum = false;
};

}  // namespace dtes
