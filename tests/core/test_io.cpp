#include <gtest/gtest.h>

#include "dtes/error.hpp"
#include "dtes/io.hpp"

TEST(Io, FortranExponents) {
  double v;
  ASSERT_TRUE(dtes::io::parse_number("0.9026E-08", v));
  EXPECT_DOUBLE_EQ(v, 0.9026e-8);
  ASSERT_TRUE(dtes::io::parse_number("1.5D-03", v));
  EXPECT_DOUBLE_EQ(v, 1.5e-3);
  EXPECT_FALSE(dtes::io::parse_number("1.5x", v));
  EXPECT_FALSE(dtes::io::parse_number("", v));
}

TEST(Io, CsvTableAndFileLineErrors) {
  auto t = dtes::io::parse_csv_table("# comment\na,b\n1,2\n3,4e1\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.column_index("b"), 1u);
  EXPECT_DOUBLE_EQ(t.rows[1][1], 40.0);
  EXPECT_EQ(t.line_of_row[1], 4u);
  try {
    dtes::io::parse_csv_table("a,b\n1,2\n3,oops\n", "t.csv");
    FAIL();
  } catch (const dtes::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.csv:3:", 0), 0u) << e.what();
  }
  EXPECT_THROW(dtes::io::parse_csv_table("a,b\n1,2,3\n", "t.csv"), dtes::InputError);
  EXPECT_THROW(t.column_index("c"), dtes::InputError);
}

TEST(Io, WhitespaceTable) {
  auto t = dtes::io::parse_whitespace_table("# MASTER\n! x\n 1.0D-05  0.9E+02\n 1.0E-04 3.0\n", "m.dat");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[0][0], 1e-5);
  EXPECT_DOUBLE_EQ(t.rows[0][1], 90.0);
}

TEST(Io, NonFiniteNumbersAreNotTableValues) {
  double v;
  EXPECT_FALSE(dtes::io::parse_number("nan", v));
  EXPECT_FALSE(dtes::io::parse_number("inf", v));
  EXPECT_FALSE(dtes::io::parse_number("1e999", v));
  EXPECT_THROW(dtes::io::parse_csv_table("a,b\n1,inf\n", "t.csv"), dtes::InputError);
}

TEST(Io, MissingColumnNamesTheHeaderLine) {
  auto t = dtes::io::parse_csv_table("# one\n# two\na,b\n1,2\n", "t.csv");
  try {
    t.column_index("c");
    FAIL();
  } catch (const dtes::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.csv:3: no column \"c\"", 0), 0u) << e.what();
  }
}

TEST(Io, UnwritableOutputIsAnInputError) {
  EXPECT_THROW(dtes::io::write_file_atomic("/nonexistent-dir/x.txt", "x"), dtes::InputError);
  EXPECT_THROW(dtes::io::create_directories("/proc/dtes-cannot-create"), dtes::InputError);
}
