#include "cadmus/record/record_target.hpp"

#include "cadmus/error.hpp"

namespace cadmus::record {

RecordTarget RecordTarget::for_path(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  RecordTarget t;
  t.path = path;
  if (extension == ".cadlog") {
    t.log = path;
    return t;
  }
  t.log = path.string() + ".cadlog";
  if (extension == ".csv") {
    t.format = RecordFormat::csv;
    t.csv = path;
  } else if (extension == ".mat") {
    t.format = RecordFormat::mat;
    t.out = path;
  } else if (extension == ".dat") {
    t.format = RecordFormat::dat;
    t.out = path.parent_path() / path.stem();
  } else {
    throw Error(ErrorCode::invalid_argument,
                "recording '" + path.string() + "': the name must end in .csv, .mat, .dat or .cadlog");
  }
  return t;
}

RecordTarget RecordTarget::log_only(const std::filesystem::path& file) {
  RecordTarget t;
  t.path = file;
  t.log = file;
  return t;
}

}  // namespace cadmus::record
