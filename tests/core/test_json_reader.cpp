#include <gtest/gtest.h>

#include "dtes_test.hpp"

#include <limits>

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
  // Removing what is not there is a typo, said (an adversarial pass: /deployment/stabilty=null left the maps on).
  EXPECT_NE(error_of([&] { dtes::apply_override(j, "/tether/diameterm=null"); })
                .find("--set /tether/diameterm=null: the mission has no field /tether/diameterm to remove"),
            std::string::npos);
  EXPECT_THROW(dtes::apply_override(j, "/=null"), InputError);
  EXPECT_TRUE(j["tether"].contains("diameter_m"));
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
  EXPECT_EQ(msg.rfind("m.json:1:10: malformed JSON", 0), 0u) << msg;  // where the number starts (issue #14)
  json j = json::parse(R"({"tether": {"diameter_m": 1e-4}})");
  dtes::apply_override(j, "/tether/diameter_m=1e999");
  EXPECT_TRUE(j["tether"]["diameter_m"].is_string());
}

TEST(JsonReader, LargeIntegersAreExactOrRejected) {
  json j = json::parse(R"({"seed": 9007199254740993, "big": 9223372036854775808, "f": 3.0, "h": 2.5})");
  JsonObject o(j, "");
  EXPECT_EQ(o.integer("seed", 0, std::numeric_limits<long long>::max()), 9007199254740993LL);
  EXPECT_NE(error_of([&] { o.integer("big", 0, std::numeric_limits<long long>::max()); }).find("/big: expected an integer"),
            std::string::npos);
  EXPECT_EQ(o.integer("f", 0, 10), 3);
  EXPECT_NE(error_of([&] { o.integer("h", 0, 10); }).find("/h"), std::string::npos);
}

TEST(JsonReader, OverrideOfArrayElements) {
  json j = json::parse(R"({"flux": [{"a": 1}, {"b": 2}]})");
  EXPECT_NE(error_of([&] { dtes::apply_override(j, "/flux/abc=1"); }).find("is not an index"), std::string::npos);
  EXPECT_NE(error_of([&] { dtes::apply_override(j, "/flux/5=1"); }).find("2-element array"), std::string::npos);
  // RFC 6901: an index has no leading zero ("01" is not element 1).
  EXPECT_NE(error_of([&] { dtes::apply_override(j, "/flux/01/b=3"); }).find("\"01\" is not an index"), std::string::npos);
  EXPECT_NE(error_of([&] { dtes::apply_override(j, "/flux/00=1"); }).find("is not an index"), std::string::npos);
  dtes::apply_override(j, "/flux/0=null");
  ASSERT_EQ(j["flux"].size(), 1u);
  EXPECT_EQ(j["flux"][0]["b"], 2);
}

// InputError carries where the error is; what() is put together in one place (format_input_error).
TEST(JsonReader, ErrorsAreStructured) {
  json j = json::parse(R"({"tether": {"diameter_m": -1}})");
  JsonObject root(j, "");
  JsonObject t = root.object("tether");
  try {
    t.number("diameter_m", Bound::positive());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.structured());
    EXPECT_EQ(e.source(), "");
    EXPECT_EQ(e.location(), "/tether/diameter_m");
    EXPECT_EQ(e.message(), "expected a number > 0, got -1");
    EXPECT_STREQ(e.what(), "/tether/diameter_m: expected a number > 0, got -1");
    // The loader names the mission file.
    const InputError named = e.in_source("m.json");
    EXPECT_EQ(named.source(), "m.json");
    EXPECT_STREQ(named.what(), "m.json: /tether/diameter_m: expected a number > 0, got -1");
  }
  try {
    dtes::parse_json_text("{\n  \"a\": 1,\n  \"b\": ,\n}", "m.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "m.json");
    EXPECT_EQ(e.location(), "3:8");  // the ',' after "b":
    EXPECT_EQ(std::string(e.what()).rfind("m.json:3:8: malformed JSON: ", 0), 0u) << e.what();
    EXPECT_STREQ(e.in_source("other.json").what(), e.what());  // it names its own file already
  }
}

TEST(JsonReader, ErrorFormatting) {
  using dtes::format_input_error;
  EXPECT_EQ(format_input_error("m.json", "/a/b", "bad"), "m.json: /a/b: bad");
  EXPECT_EQ(format_input_error("", "/a/b", "bad"), "/a/b: bad");
  EXPECT_EQ(format_input_error("flux.csv", "12", "bad"), "flux.csv:12: bad");
  EXPECT_EQ(format_input_error("flux.csv", "12:3", "bad"), "flux.csv:12:3: bad");
  EXPECT_EQ(format_input_error("m.json", "", "bad"), "m.json: bad");
  EXPECT_STREQ(InputError::at_line("flux.csv", 4, "expected a number").what(), "flux.csv:4: expected a number");
  // A bare message (every module's `throw InputError("...")`) is kept verbatim.
  const InputError bare("/deployment/law: no such law");
  EXPECT_FALSE(bare.structured());
  EXPECT_STREQ(bare.what(), "/deployment/law: no such law");
  EXPECT_STREQ(bare.in_source("m.json").what(), "m.json: /deployment/law: no such law");
  // throw_file_error's bare "FILE:LINE: ..." already names its file.
  EXPECT_STREQ(InputError("flux.csv:4: expected a number").in_source("m.json").what(), "flux.csv:4: expected a number");
  EXPECT_STREQ(InputError("m.json: x").in_source("m.json").what(), "m.json: x");
}

// Issue #28: hostile JSON is refused with its place, never a crash or a silent truncation.
static std::string input_error_of(const std::string& text) {
  try {
    (void)dtes::parse_json_text(text, "m.json");
  } catch (const dtes::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReader, NestingDeeperThanTheLimitIsRefusedWithItsPlace) {
  // 10^5 levels crashed the sweep (a recursive copy); the limit is stated and exact: 64 levels parse, 65 do not.
  const std::size_t n = dtes::kMaxJsonDepth;
  EXPECT_NO_THROW(dtes::parse_json_text(std::string(n, '[') + std::string(n, ']'), "m.json"));
  EXPECT_EQ(input_error_of(std::string(n + 1, '[') + std::string(n + 1, ']')).rfind("m.json:1:65: nested deeper than 64", 0), 0u);
  const std::string deep = "{\"schema\": 1, \"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_NE(input_error_of(deep).find("nested deeper than 64"), std::string::npos);
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  EXPECT_NE(input_error_of(objects + "1" + std::string(100000, '}')).find("nested deeper"), std::string::npos);
  // brackets inside strings are text, not nesting
  EXPECT_NO_THROW(dtes::parse_json_text("{\"a\": \"" + std::string(1000, '[') + "\"}", "m.json"));
  nlohmann::json doc = {{"a", 1}};
  EXPECT_THROW(dtes::apply_override(doc, "/a=" + std::string(70000, '[') + std::string(70000, ']')), dtes::InputError);
}

TEST(JsonReader, NulBytesAndNulCharactersInKeysAreRefused) {
  // The parser stops at a NUL as at the end of the text: "{} garbage" after it was silently ignored.
  EXPECT_EQ(input_error_of(std::string("{\"a\": 1}\n\0trailing", 18)).rfind("m.json:2:1: a NUL byte", 0), 0u);
  EXPECT_NE(input_error_of("{\"tether\": {\"a\\u0000b\": 1}}").find("/tether/a"), std::string::npos);
  EXPECT_NE(input_error_of("{\"a\\u0000\": 1}").find("a NUL character (\\u0000) in a key"), std::string::npos);
  EXPECT_NO_THROW(dtes::parse_json_text("{\"name\": \"nul \\u0000 in a value is text\"}", "m.json"));
}

TEST(JsonReader, DuplicateKeyNamesItsJsonPath) {
  // Arrays count their elements: the duplicate is in the second object of /bodies/list.
  const std::string e = input_error_of("{\"bodies\": {\"list\": [{\"m\": 1}, {\"m\": 2, \"m\": 3}]}}");
  EXPECT_EQ(e.rfind("m.json:1:41: /bodies/list/1/m: duplicate key \"m\"", 0), 0u) << e;
  EXPECT_EQ(input_error_of("{\"a/b\": {\"x\": [1, [2], 3], \"y\": 1, \"y\": 2}}").rfind("m.json:1:36: /a~1b/y: duplicate", 0),
            0u);
}
