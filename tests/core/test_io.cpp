#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "scratch_dir.hpp"
#include "dtes_test.hpp"

TEST(Io, FortranExponents) {
  double v;
  ASSERT_TRUE(dtes::io::parse_number("0.9026E-08", v));
  EXPECT_DOUBLE_EQ(v, 0.9026e-8);
  ASSERT_TRUE(dtes::io::parse_number("1.5D-03", v));
  EXPECT_DOUBLE_EQ(v, 1.5e-3);
  EXPECT_FALSE(dtes::io::parse_number("1.5x", v));
  EXPECT_FALSE(dtes::io::parse_number("", v));
  // Hexadecimal is not a table value: strtod read "0x10" as 16 (a --vary value too), and "0x1d", its 'd' taken for
  // a Fortran exponent, as 0x1e = 30.
  EXPECT_FALSE(dtes::io::parse_number("0x10", v));
  EXPECT_FALSE(dtes::io::parse_number("0x1d", v));
  EXPECT_FALSE(dtes::io::parse_number("0x1p3", v));
  EXPECT_THROW(dtes::io::parse_csv_table("a,b\n1,0x1d\n", "t.csv"), dtes::InputError);
  ASSERT_TRUE(dtes::io::parse_number(" 400", v));  // strtod's leading blanks, as before
  EXPECT_DOUBLE_EQ(v, 400.0);
  ASSERT_TRUE(dtes::io::parse_number("-2.5e+3", v));
  EXPECT_DOUBLE_EQ(v, -2500.0);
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
  // A missing parent is created (io.hpp); one under /proc cannot be.
  EXPECT_THROW(dtes::io::write_file_atomic("/proc/dtes-cannot-create/x.txt", "x"), dtes::InputError);
  EXPECT_THROW(dtes::io::create_directories("/proc/dtes-cannot-create"), dtes::InputError);
}

using dtes::test::names_in;
using dtes::test::scratch_dir;

TEST(Io, EndlessInputIsBoundedNotBadAlloc) {
  const std::string msg = dtes::test::error_of([] { dtes::io::read_file("/dev/zero", 1 << 20); });
  EXPECT_EQ(msg.rfind("/dev/zero: larger than 1 MiB", 0), 0u) << msg;
  // A regular file over the default bound is refused from its size, before reading (a sparse file costs no disk).
  const auto d = scratch_dir("io_read_huge");
  const auto huge = d / "huge.csv";
  { std::ofstream(huge) << "a,b\n"; }
  std::filesystem::resize_file(huge, dtes::io::kMaxInputFileBytes + 1);
  const std::string big = dtes::test::error_of([&] { dtes::io::read_csv_table(huge); });
  EXPECT_NE(big.find("larger than 256 MiB"), std::string::npos) << big;
  std::filesystem::remove_all(d);
}

TEST(Io, DirectoryGivenAsATableSaysSo) {
  const auto d = scratch_dir("io_read_dir");
  const std::string msg = dtes::test::error_of([&] { dtes::io::read_csv_table(d); });
  EXPECT_EQ(msg, d.string() + ": is a directory, expected a file");
  EXPECT_NE(dtes::test::error_of([] { dtes::io::read_file(""); }).find("empty"), std::string::npos);
  EXPECT_NE(dtes::test::error_of([&] { dtes::io::read_file(d / "missing.csv"); }).find("No such file or directory"),
            std::string::npos);
  std::filesystem::remove_all(d);
}

TEST(Io, Utf8ByteOrderMarkIsSkippedLikeInJson) {
  const std::string bom = "\xEF\xBB\xBF";
  const auto t = dtes::io::parse_csv_table(bom + "diameter_m,flux_m2_yr\n1e-4,2.5\n", "f.csv");
  EXPECT_EQ(t.column_index("diameter_m"), 0u);
  EXPECT_DOUBLE_EQ(t.rows[0][1], 2.5);
  const auto w = dtes::io::parse_whitespace_table(bom + "1.0 2.0\n", "f.dat");
  EXPECT_DOUBLE_EQ(w.rows[0][0], 1.0);
  const auto d = scratch_dir("io_read_bom");
  { std::ofstream(d / "f.csv") << bom << "a,b\n1,2\n"; }
  EXPECT_EQ(dtes::io::read_file(d / "f.csv"), "a,b\n1,2\n");
  EXPECT_EQ(dtes::io::read_csv_table(d / "f.csv").columns[0], "a");
  std::filesystem::remove_all(d);
}

TEST(Io, AFileThatIsNotATableIsNotEchoed) {
  const std::string binary("ssh-key\n\x01\x02secret\0bytes\n", 24);
  const std::string msg = dtes::test::error_of([&] { dtes::io::parse_csv_table(binary, "id_rsa"); });
  EXPECT_EQ(msg, "id_rsa:2: not a text table (control byte 0x01)");
  // Text that is not a table: neither the bad cell nor the "header" is quoted.
  const std::string passwd = "root:x:0:0:root:/root:/bin/bash\nalice:x:1000:1000:Alice Secret:/home/alice\n";
  const std::string cell = dtes::test::error_of([&] { dtes::io::parse_csv_table(passwd, "passwd"); });
  EXPECT_EQ(cell, "passwd:2: column 1: expected a number, got 42 characters of text");
  const auto header_only = dtes::io::parse_csv_table("root:x:0:0:/bin/bash\n1\n", "passwd");
  const std::string col = dtes::test::error_of([&] { header_only.column_index("flux"); });
  EXPECT_EQ(col.find("root"), std::string::npos) << col;
  EXPECT_EQ(col.rfind("passwd:1: no column \"flux\"", 0), 0u) << col;
  // A real table's mistakes are still quoted.
  const std::string typo = dtes::test::error_of([] { dtes::io::parse_csv_table("a,b\n1,2\n3,1.5e-3x\n", "t.csv"); });
  EXPECT_EQ(typo, "t.csv:3: column 2 (b): expected a number, got \"1.5e-3x\"");
  const std::string empty = dtes::test::error_of([] { dtes::io::parse_csv_table("a,b\n1,\n", "t.csv"); });
  EXPECT_EQ(empty, "t.csv:2: column 2 (b): expected a number, got an empty cell");
}

// An empty table has no line 0: its error is at line 1 (it said "f.csv:0: no header line"); a file of comments only
// keeps its own line.
TEST(Io, AnEmptyTableIsSaidAtLineOne) {
  EXPECT_EQ(dtes::test::error_of([] { dtes::io::parse_csv_table("", "f.csv"); }),
            "f.csv:1: empty file (expected a header line, then rows)");
  EXPECT_EQ(dtes::test::error_of([] { dtes::io::parse_whitespace_table("", "f.dat"); }), "f.dat:1: empty file");
  EXPECT_EQ(dtes::test::error_of([] { dtes::io::parse_csv_table("# a\n# b\n", "f.csv"); }), "f.csv:2: no header line");
}
