// What an analyst trips on when writing a mission (issue #25 items 2-4): a value in the wrong unit, a misspelt
// required key, and --set into a sub-object the mission leaves to its defaults.
#include <gtest/gtest.h>

#include "dtes_test.hpp"

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/mission_common.hpp"

using dtes::InputError;
using dtes::JsonObject;
using nlohmann::json;

namespace {

// The CubeSat pair of dtes init: 500 km, two bodies, a 0.5 mm Dyneema strand 2 km long.
json cubesat_pair() {
  return json::parse(R"({
    "schema": "dtes-mission/1", "name": "CubeSat pair",
    "orbit": {"altitude_km": 500, "inclination_deg": 97.4},
    "bodies": {"main": {"mass_kg": 4.0}, "sub": {"mass_kg": 1.33}},
    "tether": {"material": "dyneema_sk75", "diameter_m": 5e-4, "length_m": 2000}
  })");
}

InputError parse_error(const json& doc) {
  try {
    json copy = doc;
    JsonObject root(copy, "");
    dtes::parse_common(root);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << doc.dump();
  return InputError("");
}

}  // namespace

TEST(InputMistakes, StarterMissionParses) {
  json doc = cubesat_pair();
  JsonObject root(doc, "");
  const dtes::Common c = dtes::parse_common(root);
  EXPECT_NEAR(c.orbit.altitude_m(), 500e3, 1e-6);
}

// 700 000 "km" is 700 km written in metres: the orbit's altitude is refused with its range and that reading, at the
// field the user wrote (not at a derived quantity of another module).
TEST(InputMistakes, OrbitAltitudeInMetresIsNamedAsAUnitSlip) {
  json doc = cubesat_pair();
  doc["orbit"]["altitude_km"] = 700000;
  const InputError e = parse_error(doc);
  EXPECT_EQ(e.location(), "/orbit/altitude_km");
  EXPECT_EQ(e.message(), "expected an Earth orbit's altitude in [100, 100000] km, got 700000 km: did you mean 700 km "
                         "(700000 m)?");
  // A radius in km (6878 for 500 km) is below the Earth's surface: read as km it is an orbit.
  doc = cubesat_pair();
  doc["orbit"].erase("altitude_km");
  doc["orbit"]["radius_m"] = 6878;
  const InputError r = parse_error(doc);
  EXPECT_EQ(r.location(), "/orbit/radius_m");
  EXPECT_NE(r.message().find("got 6878 m: did you mean 6878000 m (6878 km)?"), std::string::npos)
      << r.message();
  // Beyond any reading: the range alone.
  doc = cubesat_pair();
  doc["orbit"]["altitude_km"] = 50;
  EXPECT_EQ(parse_error(doc).message(), "expected an Earth orbit's altitude in [100, 100000] km, got 50 km");
}

TEST(InputMistakes, TetherDiameterAndBodyMassInTheWrongUnit) {
  json doc = cubesat_pair();
  doc["tether"]["diameter_m"] = 0.5;  // 0.5 mm
  InputError e = parse_error(doc);
  EXPECT_EQ(e.location(), "/tether/diameter_m");
  EXPECT_EQ(e.message(), "expected a tether strand's diameter in [1e-06, 0.1] m, got 0.5 m: did you mean 0.0005 m "
                         "(0.5 mm)?");
  doc["tether"]["diameter_m"] = 500;  // 500 µm
  EXPECT_NE(parse_error(doc).message().find("did you mean 0.0005 m (500 µm)?"), std::string::npos);
  doc = cubesat_pair();
  doc["bodies"]["main"]["mass_kg"] = 4e6;  // 4 kg in milligrams: 4000 kg in grams would also be a body
  e = parse_error(doc);
  EXPECT_EQ(e.location(), "/bodies/main/mass_kg");
  EXPECT_NE(e.message().find("expected a body's mass in [0.001, 500000] kg, got 4000000 kg: did you mean 4000 kg "
                             "(4000000 g)?"),
            std::string::npos)
      << e.message();
}

// A misspelt required key: both the missing key and the key that was written instead, with the suggestion.
TEST(InputMistakes, MisspeltRequiredKeyNamesBothKeys) {
  json doc = cubesat_pair();
  doc["tether"].erase("diameter_m");
  doc["tether"]["diametr_m"] = 5e-4;
  const InputError e = parse_error(doc);
  EXPECT_EQ(e.location(), "/tether/diameter_m");
  EXPECT_NE(e.message().find("missing required field"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("/tether/diametr_m is an unknown key: did you mean diameter_m?"), std::string::npos)
      << e.message();
}

// An optional key misspelt is left over at finish(): the closest key the reader asked for is suggested.
TEST(InputMistakes, UnknownKeySuggestsTheClosestKnownKey) {
  json j = json::parse(R"({"mass_kg": 4, "drag_coeficient": 2.2})");
  JsonObject o(j, "/bodies/main");
  o.number("mass_kg");
  o.number_or("drag_area_m2", 0);
  o.number_or("drag_coefficient", 2.2);
  const std::string msg = dtes::test::error_of([&] { o.finish(); });
  EXPECT_NE(msg.find("/bodies/main/drag_coeficient: unknown key: did you mean drag_coefficient?"), std::string::npos)
      << msg;
  // Nothing close: no suggestion.
  json k = json::parse(R"({"mass_kg": 4, "colour": "red"})");
  JsonObject p(k, "/bodies/main");
  p.number("mass_kg");
  EXPECT_EQ(dtes::test::error_of([&] { p.finish(); }).find("did you mean"), std::string::npos);
  EXPECT_EQ(dtes::closest_spelling("diametr_m", {"diameter_m", "length_m"}), "diameter_m");
  EXPECT_EQ(dtes::closest_spelling("mass_kg", {"l_kg"}), "");
}

// --set into a sub-object the mission leaves to its defaults creates it (the reader fills the other fields).
TEST(InputMistakes, OverrideCreatesADefaultedSubObject) {
  json doc = json::parse(R"({"survivability": {"mission_days": 365}, "lifetime": {"atmosphere": {"kind": "vallado"}},
                             "l": [1]})");
  dtes::apply_override(doc, "/survivability/monte_carlo/trials=0");
  EXPECT_EQ(doc["survivability"]["monte_carlo"], json({{"trials", 0}}));
  EXPECT_EQ(doc["survivability"]["mission_days"], 365);
  dtes::apply_override(doc, "/lifetime/compliance/basis=worst_case");
  EXPECT_EQ(doc["lifetime"]["compliance"]["basis"], "worst_case");
  // Never a section the mission does not have (that would switch on an analysis), never through a number or a
  // missing array element.
  EXPECT_NE(dtes::test::error_of([&] { dtes::apply_override(doc, "/deployment/law/kind=x"); })
                .find("the mission has no section /deployment"),
            std::string::npos);
  EXPECT_NE(dtes::test::error_of([&] { dtes::apply_override(doc, "/survivability/mission_days/x=1"); })
                .find("/survivability/mission_days is 365 in the mission, not an object or array"),
            std::string::npos);
  EXPECT_NE(dtes::test::error_of([&] { dtes::apply_override(doc, "/l/3/x=1"); }).find("is not an index of the 1-element"),
            std::string::npos);
}
