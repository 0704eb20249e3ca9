// The malformed-FMU corpus (tests/integration/fmi.cmake): each FMU has one
// thing wrong, and loading it names the file and says what.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <string>

#include "cadmus/fmi/fmu_plant.hpp"
#include "cadmus/error.hpp"
#include "fmi/archive.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::ErrorCode;

const fs::path fmus = CADMUS_FMU_DIR;

struct Refusal {
  const char* file;
  ErrorCode code;
  const char* says;
};

// FMUs are unpacked below $TMPDIR: a folder of this test's own, so that the
// count of unpacked folders is not disturbed by other tests running beside it.
void private_temp(const char* test) {
  const fs::path dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "fmi-tmp" / test;
  fs::create_directories(dir);
  setenv("TMPDIR", dir.c_str(), 1);
}

// The temporary folders FMUs are unpacked into, for a check that none is left.
int unpacked_folders() {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
    n += e.path().filename().string().rfind("cadmus-fmu-", 0) == 0;
  }
  return n;
}

TEST(FmuCorpus, EachMalformedFmuIsRefusedNamingTheFileAndTheFault) {
  const Refusal corpus[] = {
      {"not_a_zip.fmu", ErrorCode::parse, "not an FMU: not a zip archive"},
      {"bad_no_model_description.fmu", ErrorCode::parse, "the archive has no modelDescription.xml at its root"},
      {"bad_version.fmu", ErrorCode::validation, "unknown fmiVersion '1.5': Cadmus reads FMI 2.0 and 3.0"},
      {"bad_no_binary.fmu", ErrorCode::load,
       "no binary for this platform: binaries/linux64/linear.so is not in the archive (it has binaries for win64)"},
      {"bad_missing_symbol.fmu", ErrorCode::load, "linear.so has no function fmi2GetDerivatives (Model Exchange needs it)"},
      {"bad_undeclared_vr_fmi2.fmu", ErrorCode::validation, "ModelStructure names variable index 15"},
      {"bad_undeclared_vr_fmi3.fmu", ErrorCode::validation,
       "ModelStructure Output names valueReference 15, which is not declared"},
      {"bad_start_range.fmu", ErrorCode::validation, "'k': start 101 is outside its range [0.01, 100]"},
      {"bad_traversal.fmu", ErrorCode::validation,
       "archive entry '../cadmus_fmu_traversal_probe.txt' has a '..' component that leaves the extraction folder"},
      {"bad_absolute.fmu", ErrorCode::validation, "archive entry '/tmp/cadmus_fmu_absolute_probe.txt' has an absolute path"},
      {"bad_zip_bomb.fmu", ErrorCode::validation,
       "archive entry 'resources/big.bin' would unpack to 3221225472 bytes, more than the limit of 1073741824 bytes "
       "for one entry (a zip bomb?)"},
      {"bad_zip_lying_size.fmu", ErrorCode::validation,
       "archive entry 'resources/big.bin' unpacks to more than the 1000 bytes its header declares"},
      {"bad_instantiate.fmu", ErrorCode::load,
       "fmi3InstantiateModelExchange failed: this model refuses to be instantiated (a test of the error path)"},
      {"bad_string_input_fmi2.fmu", ErrorCode::validation, "'label' is a String input"},
      {"bad_string_input_fmi3.fmu", ErrorCode::validation, "'label' is a String input"},
      {"bad_clock.fmu", ErrorCode::validation, "'tick' is a Clock: FMI 3 clocks are not supported"},
      {"bad_array.fmu", ErrorCode::validation, "'taps' is an array: FMI 3 arrays are not supported"},
  };
  private_temp("corpus");
  const int folders_before = unpacked_folders();
  for (const auto& r : corpus) {
    const fs::path file = fmus / r.file;
    try {
      (void)cadmus::fmi::load_fmu(file);
      ADD_FAILURE() << r.file << " was loaded";
    } catch (const cadmus::Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.code(), r.code) << r.file << ": " << what;
      EXPECT_NE(what.find(file.string()), std::string::npos) << "the message names the file: " << what;
      EXPECT_NE(what.find(r.says), std::string::npos) << r.file << ": " << what;
    }
  }
  EXPECT_EQ(unpacked_folders(), folders_before) << "a refused FMU leaves no folder behind";
}

TEST(FmuCorpus, AnArchiveThatLeavesItsFolderExtractsNothingAnywhere) {
  const fs::path outside = fs::temp_directory_path() / "cadmus_fmu_traversal_probe.txt";
  const fs::path absolute = "/tmp/cadmus_fmu_absolute_probe.txt";
  fs::remove(outside);
  fs::remove(absolute);
  EXPECT_THROW((void)cadmus::fmi::load_fmu(fmus / "bad_traversal.fmu"), cadmus::Error);
  EXPECT_THROW((void)cadmus::fmi::load_fmu(fmus / "bad_absolute.fmu"), cadmus::Error);
  EXPECT_FALSE(fs::exists(outside));
  EXPECT_FALSE(fs::exists(absolute));
}

// The limits on what an archive unpacks to, with limits small enough to reach
// with the test FMU: one entry past the entry limit, or all of them past the
// total, is refused before a byte is written, naming the file and the entry.
TEST(FmuCorpus, AnArchivePastTheSizeLimitsIsRefusedBeforeExtraction) {
  private_temp("limits");
  const int before = unpacked_folders();
  const fs::path file = fmus / "linear_fmi2.fmu";
  const auto whole = cadmus::fmi::extract_fmu(file);
  const auto binary = fs::file_size(whole.root() / "binaries/linux64/linear.so");
  const auto xml = fs::file_size(whole.root() / "modelDescription.xml");
  for (const cadmus::fmi::ExtractLimits limits : {cadmus::fmi::ExtractLimits{binary - 1, binary + xml},
                                                  cadmus::fmi::ExtractLimits{binary, binary + xml - 1}}) {
    try {
      (void)cadmus::fmi::extract_fmu(file, limits);
      ADD_FAILURE() << "extracted past the limits " << limits.entry_bytes << ", " << limits.total_bytes;
    } catch (const cadmus::Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.code(), ErrorCode::validation) << what;
      EXPECT_NE(what.find(file.string() + ": archive entry '"), std::string::npos) << what;
      EXPECT_NE(what.find("nothing was extracted"), std::string::npos) << what;
    }
  }
  EXPECT_NO_THROW((void)cadmus::fmi::extract_fmu(file, {binary, binary + xml})) << "exactly at the limits";
  EXPECT_EQ(unpacked_folders(), before + 1) << "only `whole` is left while it lives";
}

TEST(FmuCorpus, EntryNamesAreJudgedBeforeExtraction) {
  using cadmus::fmi::unsafe_entry_reason;
  EXPECT_EQ(unsafe_entry_reason("binaries/linux64/m.so"), "");
  EXPECT_EQ(unsafe_entry_reason("resources/..data"), "") << "'..data' is a name, not a parent";
  EXPECT_NE(unsafe_entry_reason("resources/../../etc/passwd"), "");
  EXPECT_NE(unsafe_entry_reason(".."), "");
  EXPECT_NE(unsafe_entry_reason("/etc/passwd"), "");
  EXPECT_NE(unsafe_entry_reason("C:/x"), "");
  EXPECT_NE(unsafe_entry_reason("a\\..\\b"), "");
}

TEST(FmuCorpus, AStringParameterIsLeftOutAndSaidSo) {
  for (const char* name : {"string_parameter_fmi2.fmu", "string_parameter_fmi3.fmu"}) {
    testing::internal::CaptureStderr();
    auto p = cadmus::fmi::load_fmu(fmus / name);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find(std::string(name) + ": String variable 'label' is left out of the plant's variables"),
              std::string::npos)
        << err;
    EXPECT_THROW((void)p.index_of("label"), cadmus::Error);
    p.step_checked();  // the rest runs
    EXPECT_GT(p.time_s(), 0.0);
  }
}

TEST(FmuCorpus, TheUnpackedFilesGoWithThePlant) {
  private_temp("lifetime");
  const int before = unpacked_folders();
  {
    const auto p = cadmus::fmi::load_fmu(fmus / "linear_fmi2.fmu");
    EXPECT_EQ(unpacked_folders(), before + 1);
  }
  EXPECT_EQ(unpacked_folders(), before);
}

}  // namespace
