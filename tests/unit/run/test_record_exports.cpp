// The exports' own rules, checked from C++: MATLAB names, float32 rounding at
// the edges, the CSV options refused, unwritable outputs named. What the
// files hold is checked by independent readers (tests/integration/record.cmake).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "cadmus/error.hpp"
#include "cadmus/record/column_selection.hpp"
#include "cadmus/record/csv_export.hpp"
#include "cadmus/record/dat_export.hpp"
#include "cadmus/record/mat_export.hpp"
#include "cadmus/record/matlab_names.hpp"
#include "test_record_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::record;
using namespace cadmus::record::test;

TEST(RecordMatlabNames, BecomeValidIdentifiers) {
  EXPECT_EQ(matlab_name("omega"), "omega");
  EXPECT_EQ(matlab_name("taps[12]"), "taps_12");
  EXPECT_EQ(matlab_name("2nd-order"), "x2nd_order");
  EXPECT_EQ(matlab_name("a..b"), "a_b");
  EXPECT_EQ(matlab_name("_hidden"), "x_hidden");
  EXPECT_EQ(matlab_name("end"), "end_");
  EXPECT_EQ(matlab_name("for"), "for_");
  EXPECT_EQ(matlab_name(""), "x");
  EXPECT_EQ(matlab_name("[]"), "x");
  EXPECT_EQ(matlab_name("\xC3\xA9t\xC3\xA9"), "t");  // non-ASCII letters are not MATLAB's
  EXPECT_EQ(matlab_name(std::string(80, 'a')), std::string(63, 'a'));
}

TEST(RecordMatlabNames, AreMadeUnique) {
  const std::vector<std::string> names{
      "time_s", "a[1]", "a_1", "a(1)", std::string(70, 'b'), std::string(64, 'b')};
  const std::vector<std::string> reserved{"cadmus_info"};
  const auto out = matlab_names(names, reserved);
  EXPECT_EQ(out[0], "time_s");
  EXPECT_EQ(out[1], "a_1");
  EXPECT_EQ(out[2], "a_1_2");
  EXPECT_EQ(out[3], "a_1_3");
  EXPECT_EQ(out[4], std::string(63, 'b'));
  EXPECT_EQ(out[5], std::string(61, 'b') + "_2");
  EXPECT_EQ(matlab_names(std::vector<std::string>{"cadmus_info"}, reserved)[0], "cadmus_info_2");
}

TEST(RecordFloat32, RoundsToNearestEvenAndOverflowsToInfinity) {
  constexpr double fmax = std::numeric_limits<float>::max();
  constexpr float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(to_float32(fmax), std::numeric_limits<float>::max());
  EXPECT_EQ(to_float32(fmax + 0x1p102), std::numeric_limits<float>::max());
  EXPECT_EQ(to_float32(fmax + 0x1p103), inf);  // the tie goes to the even neighbour, 2^128
  EXPECT_EQ(to_float32(-fmax - 0x1p103), -inf);
  EXPECT_EQ(to_float32(-1e300), -inf);
  EXPECT_EQ(to_float32(1 + 0x1p-24), 1.0f);                 // tie, to even
  EXPECT_EQ(to_float32(1 + 3 * 0x1p-24), 1.0f + 0x1p-22f);  // tie, to even
  EXPECT_TRUE(std::signbit(to_float32(-1e-50)));
  EXPECT_TRUE(std::isnan(to_float32(std::nan(""))));
}

TEST(RecordCsvExport, RefusesSeparatorsThatCannotBeReadBack) {
  ScratchDir dir;
  { LogRecorder recorder(dir / "a.log", layout_with(2)); }
  const LogReader log(dir / "a.log");
  const auto refused = [&](CsvFormat f, const std::string& needle) {
    try {
      export_csv(log, dir / "a.csv", {}, f);
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const cadmus::Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused({',', ','}, "CSV delimiter ',' is also the decimal separator");
  refused({';', ';'}, "CSV decimal separator ';': must be '.' or ','");
  refused({'e', '.'}, "CSV delimiter 'e': it would be read as part of a number");
  refused({'-', '.'}, "CSV delimiter '-'");
  refused({'"', '.'}, "CSV delimiter '\"'");
  ExportSelection s;
  s.every = 0;
  try {
    export_csv(log, dir / "a.csv", s, {});
    ADD_FAILURE() << "accepted every = 0";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("every = 0"), std::string::npos) << e.what();
  }
}

TEST(RecordExports, UnwritableOutputsAreNamed) {
  ScratchDir dir;
  {
    LogRecorder recorder(dir / "a.log", layout_with(2));
    recorder.push(awkward_record(0, 2));
  }
  const LogReader log(dir / "a.log");
  const fs::path missing = dir / "no/such/folder";
  const auto names_it = [&](auto&& call, const std::string& needle) {
    try {
      call();
      ADD_FAILURE() << "wrote into a missing folder: " << needle;
    } catch (const cadmus::Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  names_it([&] { export_csv(log, missing / "x.csv", {}); },
           "cannot write CSV export '" + (missing / "x.csv").string() + "'");
  names_it([&] { export_mat(log, missing / "x.mat", {}); },
           "cannot write MAT export '" + (missing / "x.mat").string() + "'");
  names_it([&] { export_dat(log, missing / "x", {}); }, (missing / "x_time_s.dat").string());
  ExportSelection unknown;
  unknown.variables = {"omega"};
  names_it(
      [&] { export_csv(log, dir / "x.csv", unknown); },
      "export of '" + (dir / "a.log").string() + "': unknown variable 'omega' (recorded: c0, c1)");
}

TEST(RecordColumnSelection, SplitsCommaLists) {
  EXPECT_EQ(split_names(" a, b ,,taps "), (std::vector<std::string>{"a", "b", "taps"}));
  EXPECT_TRUE(split_names("").empty());
}

}  // namespace
