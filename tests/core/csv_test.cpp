// Unit tests of CSV reading and writing.
#include "engine/core/csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "tests/test_tmpdir.h"

using ::testing::HasSubstr;
namespace csv = ped::csv;

TEST(Csv, ParsesCommaSemicolonTabCommentsAndBom) {
  const auto a = csv::parse("# exported by LS-PrePost\nt_s,ax\n0,1\n0.001,2.5\n\n", "a.csv");
  EXPECT_EQ(a.names, (std::vector<std::string>{"t_s", "ax"}));
  EXPECT_EQ(a.rows(), 2u);
  EXPECT_DOUBLE_EQ(a.column("ax")[1], 2.5);
  const auto b = csv::parse("\xEF\xBB\xBF\"t_ms\";\"a_g\"\r\n0;1e2\r\n1;2\r\n", "b.csv");
  EXPECT_EQ(b.names, (std::vector<std::string>{"t_ms", "a_g"}));
  EXPECT_DOUBLE_EQ(b.column("a_g")[0], 100.0);
  const auto c = csv::parse("t\tx\n0\t-1.5\n", "c.csv");
  const auto d = csv::parse("$ LS-DYNA nodout\nt_ms,ax_g\n$ comment\n0,1\n", "d.csv");
  EXPECT_EQ(d.rows(), 1u);
  EXPECT_DOUBLE_EQ(c.column("x")[0], -1.5);
}

TEST(Csv, NonNumericCellNamesLineColumnAndColumnName) {
  try {
    csv::parse("t_s,ax\n0,1\n0.1,abc\n", "h.csv");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_STREQ(e.what(), "h.csv:3:5: column 'ax': expected a number, found 'abc'");
  }
}

TEST(Csv, WrongCellCountAndMissingColumn) {
  try {
    csv::parse("t_s,ax\n0,1,2\n", "h.csv");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_STREQ(e.what(), "h.csv:2: expected 2 cells as in the header, found 3");
  }
  const auto t = csv::parse("t_s,ax\n0,1\n", "h.csv");
  try {
    t.column("ay");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_STREQ(e.what(), "h.csv: no column 'ay' (the columns are: t_s, ax)");
  }
  EXPECT_THROW(csv::parse("", "e.csv"), ped::InputError);
  EXPECT_THROW(csv::parse("a,a\n1,2\n", "d.csv"), ped::InputError);
}

TEST(Csv, WriteThenReadRoundTrips) {
  const ped::test::TempDir dir;
  const std::string p = dir / "x.csv";
  csv::write(p, {"t_s", "f_N"}, {{0.0, 0.1, 0.2}, {1.0, -2.5, 1e-12}});
  const auto t = csv::read(p);
  EXPECT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.column("f_N")[2], 1e-12);
  EXPECT_FALSE(std::filesystem::exists(p + ".part"));

  {
    csv::Writer w(dir / "y.csv", {"a", "b"}, 1);
    w.row({1, 2});
    EXPECT_THROW(w.row({1}), ped::InputError);
    // Rows are on disk before close: a killed run keeps them.
    EXPECT_EQ(csv::read(dir / "y.csv").rows(), 1u);
  }
}
