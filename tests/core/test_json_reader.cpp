#include <gtest/gtest.h>

#include "dtes_test.hpp"

#include "dtes/json_reader.hpp"

using dtes::Bound;
using dtes::InputError;
using dtes::JsonObject;
using nlohmann::json;

using dtes::test::error_of;

TEST(JsonReader, NamesPathOfMissingWrongTypeAndRange) {
  json j = json::parse(R"({"a": {"m_kg": -1, "s": "x", "k": 2.5}})");
  JsonObject root(j, "");
  JsonObject a = root.object("a");
  EXPECT_NE(error_of([&] { a.number("m_kg", Bound::positive()); }).find("/a/m_kg: expected a number > 0, got -1"),
            std::string::npos);
  EXPECT_NE(error_of([&] { a.number("s"); }).find("/a/s: expected a finite number"), std::string::npos);
  EXPECT_NE(error_of([&] { a.number("missing"); }).find("/a/missing: missing required field"), std::string::npos);
  EXPECT_NE(error_of([&] { a.integer("k", 0, 10); }).find("/a/k: expected an integer"), std::string::npos);
}

TEST(JsonReader, UnknownKeysAreErrors) {
  json j = json::parse(R"({"mass_kg": 1, "mass_kgg": 2})");
  JsonObject o(j, "/bodies/main");
  o.number("mass_kg");
  EXPECT_NE(error_of([&] { o.finish(); }).find("/bodies/main/mass_kgg: unknown key"), std::string::npos);
}

TEST(JsonReader, MalformedJsonGivesLineAndColumn) {
  const std::string text = "{\n  \"a\": 1,\n  \"b\": ,\n}";
  std::string msg = error_of([&] { dtes::parse_json_text(text, "m.json"); });
  EXPECT_EQ(msg.rfind("m.json:3:", 0), 0u) << msg;
}

TEST(JsonReader, OverrideByPointer) {
  json j = json::parse(R"({"tether": {"diameter_m": 1e-4}, "l": [1, 2]})");
  dtes::apply_override(j, "/tether/diameter_m=3e-4");
  EXPECT_DOUBLE_EQ(j["tether"]["diameter_m"].get<double>(), 3e-4);
  dtes::apply_override(j, "/l/1=5");
  EXPECT_EQ(j["l"][1].get<int>(), 5);
  dtes::apply_override(j, "/tether/kind=abc");
  EXPECT_EQ(j["tether"]["kind"], "abc");
  dtes::apply_override(j, "/tether/kind=null");
  EXPECT_FALSE(j["tether"].contains("kind"));
  EXPECT_THROW(dtes::apply_override(j, "/nope/x=1"), InputError);
  EXPECT_THROW(dtes::apply_override(j, "tether=1"), InputError);
}

TEST(JsonReader, ArrayElementErrorsNameTheIndex) {
  json j = json::parse(R"({"l_m": [1, -2]})");
  JsonObject o(j, "/lifetime");
  EXPECT_NE(error_of([&] { o.number_array("l_m", Bound::positive()); }).find("/lifetime/l_m/1: expected a number > 0"),
            std::string::npos);
}

TEST(JsonReader, NumberOverflowIsAnInputError) {
  // Found by fuzz_mission: nlohmann reports this as out_of_range, not a parse error.
  std::string msg = error_of([&] { dtes::parse_json_text("{\"E_Pa\": 5.0e1001}", "m.json"); });
  EXPECT_EQ(msg.rfind("m.json: malformed JSON", 0), 0u) << msg;
  json j = json::parse(R"({"tether": {"diameter_m": 1e-4}})");
  dtes::apply_override(j, "/tether/diameter_m=1e999");
  EXPECT_TRUE(j["tether"]["diameter_m"].is_string());
}
