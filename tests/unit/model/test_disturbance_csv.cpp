// A disturbance from one column of a delimited text file: selection by name or
// index, header or not, delimiter and decimal sign, and the refusals' messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/csv_column.hpp"
#include "test_disturbance_support.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::model::CsvColumn;
using cadmus::model::CsvFormat;
using cadmus::model::load_csv_source;
using cadmus::model::read_csv_column;
using cadmus::model::RecordEnd;
using Values = std::vector<double>;

using cadmus_test::expect_contains;

// The test's own file; each call replaces it, after the previous one was read.
fs::path write_text(const std::string& text) {
  const fs::path path = cadmus_test::scratch_path("data.csv");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

// The message of the cadmus::Error that reading the column throws.
std::string refusal(const fs::path& path, const CsvColumn& column, const CsvFormat& format = {}) {
  return cadmus_test::invalid_argument_message(
      [&] { (void)read_csv_column(path, column, format); });
}

const std::string recording =
    "time, torque_nm, force_n\n"
    "0.000, 1.5, -10\n"
    "0.001, 2.5, -20\n"
    "0.002, -3.25e1, +30\n";

TEST(CsvColumn, ByHeaderNameOrIndex) {
  const auto path = write_text(recording);
  EXPECT_EQ(read_csv_column(path, std::string("torque_nm")), (Values{1.5, 2.5, -32.5}));
  EXPECT_EQ(read_csv_column(path, std::size_t{2}), (Values{-10, -20, 30}));
}

TEST(CsvColumn, WithoutHeaderEveryLineIsData) {
  const auto path = write_text("1;2\n3;4\n");
  EXPECT_EQ(read_csv_column(path, std::size_t{1}, {.has_header = false, .delimiter = ';'}),
            (Values{2, 4}));
}

TEST(CsvColumn, DecimalCommaWithSemicolons) {
  // What a spreadsheet in a decimal-comma locale writes (thesis section 4.3.3's options).
  const auto path = write_text("\"t\";\"F\"\r\n0;1,25\r\n\r\n0,001;-2,5\r\n");
  EXPECT_EQ(read_csv_column(path, std::string("F"), {.delimiter = ';', .decimal_separator = ','}),
            (Values{1.25, -2.5}));
}

TEST(CsvColumn, TabDelimitedWithBlankLinesAndCrLf) {
  const auto path = write_text("a\tb\r\n\r\n 7 \t 8 \r\n\n9\t10\n\n");
  EXPECT_EQ(read_csv_column(path, std::string("b"), {.delimiter = '\t'}), (Values{8, 10}));
}

TEST(CsvColumn, UnknownColumnListsTheHeader) {
  const auto m = refusal(write_text(recording), std::string("speed"));
  expect_contains(m, "no column named 'speed'");
  expect_contains(m, "'time', 'torque_nm', 'force_n'");
}

TEST(CsvColumn, NonNumericCellNamesFileLineAndColumn) {
  const auto path = write_text("time,torque_nm\n0,1\n0.001,abc\n");
  const auto m = refusal(path, std::string("torque_nm"));
  expect_contains(m, path.string());
  expect_contains(m, "line 3");
  expect_contains(m, "column 'torque_nm' (index 1)");
  expect_contains(m, "'abc' is not a finite number");
}

TEST(CsvColumn, NanAndTrailingGarbageAreNotNumbers) {
  expect_contains(refusal(write_text("x\n1\nnan\n"), std::size_t{0}), "line 3");
  expect_contains(refusal(write_text("x\n1.5V\n"), std::size_t{0}), "'1.5V' is not");
  expect_contains(refusal(write_text("x\n\n   \n"), std::size_t{0}), "no data rows");
  // A decimal comma in a file read with the default '.' is caught, not truncated to 1.
  expect_contains(refusal(write_text("x;y\n1,5;2\n"), std::size_t{0}, {.delimiter = ';'}),
                  "'1,5' is not");
}

TEST(CsvColumn, ShortRowNamesItsLine) {
  const auto m = refusal(write_text("a,b,c\n1,2,3\n4,5\n"), std::string("c"));
  expect_contains(m, "line 3 has 2 cells");
}

TEST(CsvColumn, IndexBeyondTheHeaderIsRefused) {
  expect_contains(refusal(write_text(recording), std::size_t{3}), "has 3 columns");
}

TEST(CsvColumn, NameNeedsAHeaderAndMustBeUnique) {
  expect_contains(refusal(write_text("1,2\n"), std::string("a"), {.has_header = false}),
                  "no header row");
  expect_contains(refusal(write_text("a,b,a\n1,2,3\n"), std::string("a")),
                  "appears twice in the header (indices 0 and 2)");
}

TEST(CsvColumn, MissingFileAndClashingSeparators) {
  const fs::path missing = fs::path(testing::TempDir()) / "cadmus_no_such_file.csv";
  const auto m = refusal(missing, std::size_t{0});
  expect_contains(m, missing.string());
  expect_contains(m, "found 0 samples");
  expect_contains(refusal(write_text(recording), std::size_t{0}, {.decimal_separator = ','}),
                  "both ','");
}

TEST(CsvColumn, SourcePlaysAWindowOfTheColumn) {
  auto s = load_csv_source(write_text(recording), std::string("force_n"), {},
                           {.start_sample = 1, .count = 2, .end = RecordEnd::hold_last}, 1e-3);
  EXPECT_EQ(s.sample(0), -20.0);
  EXPECT_EQ(s.sample(1), 30.0);
  EXPECT_EQ(s.sample(5), 30.0);
  try {
    (void)load_csv_source(write_text(recording), std::string("force_n"), {},
                          {.start_sample = 2, .count = 2}, 1e-3);
    ADD_FAILURE() << "a window beyond the column was accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::size_mismatch);
    expect_contains(e.what(), "column 'force_n': found 3 samples");
  }
}

}  // namespace
