// One disturbance's source and its keys: which keys apply depends on the
// source (the format table's `for` column).
#include <cmath>

#include "format_table.hpp"
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

const std::vector<std::pair<std::string, SourceKind>> sources = {
    {"constant", SourceKind::constant}, {"pulse", SourceKind::pulse},
    {"random", SourceKind::random},     {"float32", SourceKind::float32_file},
    {"csv", SourceKind::csv_column},    {"gcode", SourceKind::gcode}};

std::string source_name(SourceKind kind) {
  for (const auto& [name, k] : sources) {
    if (k == kind) return name;
  }
  return {};
}

struct Fields {
  SectionReader& r;
  const YAML::Node& v;
  const std::string& context;

  void number(const char* field, double& out) const {
    if (const auto f = v[field]) out = r.number(f, std::string(field) + " of " + context).value_or(out);
  }
  void positive(const char* field, double& out) const {
    if (const auto f = v[field]) {
      out = r.number(f, std::string(field) + " of " + context).value_or(out);
      if (!(out > 0.0) || !std::isfinite(out)) r.error(f, std::string(field) + " of " + context + " must be positive");
    }
  }
};

void generated(const Fields& f, DisturbanceBinding& d) {
  f.number("scale", d.scale);
  f.number("value", d.value);
  f.number("amplitude", d.amplitude);
  f.number("period", d.period_s);
  f.number("duty", d.duty);
  f.number("start", d.start_s);
  f.number("mean", d.mean);
  f.number("min", d.minimum);
  f.number("max", d.maximum);
  f.number("std", d.standard_deviation);
  if (const auto s = f.v["stream"]) d.stream = f.r.count(s, "stream").value_or(0);
  if (const auto n = f.v["distribution"]) {
    f.r.choose<std::string>(n, "distribution",
                            {{"uniform", "uniform"}, {"normal", "normal"}, {"truncated_normal", "truncated_normal"}},
                            d.distribution);
  }
}

// `source: gcode`: which axis and quantity of the trajectory, its travel and feed settings.
void gcode(const Fields& f, DisturbanceBinding& d) {
  if (const auto a = f.v["axis"]) {
    f.r.choose<std::string>(a, "axis of " + f.context, {{"x", "x"}, {"y", "y"}, {"z", "z"}}, d.axis);
  } else {
    f.r.error(f.v, f.context + " needs 'axis': x, y or z");
  }
  if (const auto q = f.v["quantity"]) {
    f.r.choose<std::string>(q, "quantity of " + f.context,
                            {{"position", "position"}, {"velocity", "velocity"}}, d.quantity);
  }
  f.positive("acceleration", d.acceleration);
  f.positive("rapid", d.rapid);
  f.number("travel_min", d.travel_min);
  f.number("travel_max", d.travel_max);
  if (!(d.travel_min < d.travel_max)) f.r.error(f.v, f.context + ": travel_min must be below travel_max");
}

void recorded(const Fields& f, DisturbanceBinding& d) {
  SectionReader& r = f.r;
  const YAML::Node& v = f.v;
  if (const auto c = v["column"]) d.column = r.scalar(c, "column of " + f.context).value_or("");
  if (d.kind == SourceKind::csv_column && d.column.empty()) r.error(v, f.context + " needs 'column'");
  if (const auto h = v["header"]) d.header = r.scalar(h, "header").value_or("true") != "false";
  if (const auto c = v["delimiter"]) d.delimiter = r.scalar(c, "delimiter").value_or(",").c_str()[0];
  if (const auto c = v["decimal"]) d.decimal = r.scalar(c, "decimal separator").value_or(".").c_str()[0];
  if (const auto s = v["start_sample"]) d.start_sample = r.integer(s, "start sample").value_or(0);
  if (const auto c = v["count"]) d.count = r.integer(c, "count").value_or(0);
  if (const auto e = v["end"]) {
    r.choose<bool>(e, "end of record", {{"repeat", false}, {"hold", true}}, d.hold_last);
  }
}

void file(const Fields& f, DisturbanceBinding& d) {
  if (const auto n = f.v["file"]) d.file = f.r.scalar(n, "file of " + f.context).value_or("");
  if (const auto m = f.v["made_by"]) d.made_by = f.r.scalar(m, "made_by of " + f.context).value_or("");
  if (d.kind == SourceKind::gcode) gcode(f, d);
  if ((d.kind == SourceKind::float32_file || d.kind == SourceKind::csv_column || d.kind == SourceKind::gcode) &&
      d.file.empty()) {
    f.r.error(f.v, f.context + " needs 'file'");
  }
}

}  // namespace

void read_source(SectionReader& r, const YAML::Node& v, DisturbanceBinding& d) {
  const std::string context = "disturbance '" + d.variable.text() + "'";
  const auto source = v["source"];
  if (!source) return r.error(v, context + " needs 'source': constant, pulse, random, float32, csv or gcode");
  r.choose<SourceKind>(source, "disturbance source", sources, d.kind);
  r.check_keys(v, "disturbance", context, source_name(d.kind));
  const Fields f{r, v, context};
  generated(f, d);
  file(f, d);
  recorded(f, d);
}

}  // namespace cadmus::scenario
