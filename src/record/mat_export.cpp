#include "cadmus/record/mat_export.hpp"

#include <matio.h>

#include <array>
#include <ctime>
#include <memory>

#include "cadmus/error.hpp"
#include "cadmus/record/matlab_names.hpp"

namespace cadmus::record {

namespace {

constexpr const char* info_name = "cadmus_info";

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

[[noreturn]] void refuse(const std::filesystem::path& out, const std::string& why) {
  throw Error(ErrorCode::io,
              "cannot write MAT export '" + out.string() + "': " + why);
}

// matio copies the data (no MAT_F_DONT_COPY_DATA), so the variable owns what it frees.
MatVar column_vector(const char* name, std::vector<double>& values) {
  std::array<std::size_t, 2> dims{values.size(), 1};
  return MatVar(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims.data(), values.data(), 0));
}

MatVar text(const std::string& s) {
  std::array<std::size_t, 2> dims{1, s.size()};
  return MatVar(Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims.data(),
                              const_cast<char*>(s.data()), 0));
}

MatVar scalar(double v) {
  std::array<std::size_t, 2> dims{1, 1};
  return MatVar(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims.data(), &v, 0));
}

MatVar uint64_scalar(std::uint64_t v) {
  std::array<std::size_t, 2> dims{1, 1};
  return MatVar(Mat_VarCreate(nullptr, MAT_C_UINT64, MAT_T_UINT64, 2, dims.data(), &v, 0));
}

// texts.size() x 1 cell of char rows; the cell takes ownership of them.
MatVar cell_of(const std::vector<std::string>& texts) {
  std::array<std::size_t, 2> dims{texts.size(), 1};
  MatVar cell(Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims.data(), nullptr, 0));
  for (std::size_t i = 0; cell && i < texts.size(); ++i) {
    MatVar t = text(texts[i]);
    if (!t) return nullptr;
    Mat_VarSetCell(cell.get(), static_cast<int>(i), t.release());
  }
  return cell;
}

// A 1x1 struct with the given fields; the struct takes ownership of them.
MatVar structure(const char* name, std::vector<std::pair<std::string, MatVar>> fields) {
  std::vector<const char*> names;
  for (const auto& f : fields) names.push_back(f.first.c_str());
  names.push_back(nullptr);
  std::array<std::size_t, 2> dims{1, 1};
  MatVar s(Mat_VarCreateStruct2(name, 2, dims.data(), names.data()));
  if (!s) return s;
  for (auto& f : fields) {
    if (!f.second) return nullptr;
    Mat_VarSetStructFieldByName(s.get(), f.first.c_str(), 0, f.second.release());
  }
  return s;
}

std::string utc_text(std::int64_t unix_ns) {
  const std::time_t seconds = static_cast<std::time_t>(unix_ns / 1000000000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

MatVar info(const LogReader& log, const ExportSelection& selection,
            const std::vector<std::string>& names, const std::vector<std::string>& units) {
  const LogHeader& h = log.header();
  std::vector<std::pair<std::string, MatVar>> unit_fields;
  for (std::size_t i = 0; i < names.size(); ++i) unit_fields.emplace_back(names[i], text(units[i]));
  std::vector<std::pair<std::string, MatVar>> fields;
  fields.emplace_back("plant", text(h.layout.plant_name));
  fields.emplace_back("scenario", text(h.layout.scenario_file));
  fields.emplace_back("seed", uint64_scalar(h.layout.seed));
  fields.emplace_back("step_s", scalar(h.layout.step_s));
  fields.emplace_back("record_every", scalar(static_cast<double>(h.record_every)));
  fields.emplace_back("export_every", scalar(static_cast<double>(selection.every)));
  fields.emplace_back("start_utc", text(utc_text(h.start_unix_ns)));
  fields.emplace_back("units", structure(nullptr, std::move(unit_fields)));
  std::vector<double> steps, times;
  for (const auto& e : log.events()) {
    steps.push_back(static_cast<double>(e.step));
    times.push_back(e.time_s);
  }
  fields.emplace_back("event_step", column_vector(nullptr, steps));
  fields.emplace_back("event_time_s", column_vector(nullptr, times));
  fields.emplace_back("event_text", cell_of(event_texts(log)));
  return structure(info_name, std::move(fields));
}

}  // namespace

std::vector<std::string> export_mat(const LogReader& log, const std::filesystem::path& out,
                                    const ExportSelection& selection, MatVersion version) {
  const ExportPlan plan = plan_export(log, selection);
  const std::vector<std::string> reserved{info_name};
  const std::vector<std::string> names = matlab_names(plan.names, reserved);
  std::unique_ptr<mat_t, MatCloser> mat(
      Mat_CreateVer(out.c_str(), nullptr, version == MatVersion::v5 ? MAT_FT_MAT5 : MAT_FT_MAT73));
  if (!mat) refuse(out, "libmatio cannot create it");
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::vector<double> values = planned_column(log, plan, plan.positions[i]);
    MatVar var = column_vector(names[i].c_str(), values);
    if (!var || Mat_VarWrite(mat.get(), var.get(), MAT_COMPRESSION_NONE) != 0)
      refuse(out, "libmatio failed writing variable '" + names[i] + "'");
  }
  MatVar meta = info(log, selection, names, plan.units);
  if (!meta || Mat_VarWrite(mat.get(), meta.get(), MAT_COMPRESSION_NONE) != 0)
    refuse(out, std::string("libmatio failed writing ") + info_name);
  if (Mat_Close(mat.release()) != 0) refuse(out, "libmatio failed closing it");
  return names;
}

}  // namespace cadmus::record
