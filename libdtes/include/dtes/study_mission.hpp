#pragma once
// The `mission` key of a study file (a trade study, dtes-sweep/1; an optimization, dtes-optimize/1): the mission
// file, relative to the study file. Both readers take it here, so both say its errors alike.
#include <filesystem>
#include <string>

#include "dtes/error.hpp"
#include "dtes/json_reader.hpp"

namespace dtes {

// The mission file `t`'s "mission" names, joined to `file`'s directory. "" is refused at /mission: joined, it named
// the study file's directory, and the reader said "input file name is empty" of no file and no key.
inline std::string study_mission_file(JsonObject& t, const std::string& file) {
  const std::string mission = t.string("mission", Doc{"the mission file, relative to this one"});
  if (mission.empty()) throw InputError::at_pointer(t.path_of("mission"), "expected a mission file name, got \"\"");
  return (std::filesystem::path(file).parent_path() / mission).string();
}

}  // namespace dtes
