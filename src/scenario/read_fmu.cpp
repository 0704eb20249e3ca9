// `fmu:` {interface, solver, step, substeps, event_tolerance, instance, logging}:
// how an FMU plant runs (applied by the FMU loader, docs/fmi.md).
#include "section_readers.hpp"

namespace cadmus::scenario {

void read_fmu(SectionReader& r, const YAML::Node& n, FmuSpec& f) {
  f.where = SectionReader::at(n);
  f.given = true;
  if (!r.expect_map(n, "fmu")) return;
  r.check_keys(n, "fmu", "fmu");
  if (const auto i = n["interface"]) {
    r.choose<std::string>(i, "fmu interface", {{"model_exchange", "model_exchange"}, {"co_simulation", "co_simulation"}},
                          f.interface);
  }
  if (const auto s = n["solver"]) {
    r.choose<std::string>(s, "fmu solver", {{"euler", "euler"}, {"heun", "heun"}, {"rk4", "rk4"}}, f.solver);
  }
  if (const auto h = n["step"]) {
    f.step_s = r.number(h, "fmu step");
    if (f.step_s && !(*f.step_s > 0.0)) r.error(h, "fmu step must be a positive time in seconds");
    else if (f.step_s) r.seconds_in_range(h, "step", *f.step_s);
  }
  if (const auto k = n["substeps"]) f.substeps = r.positive_integer(k, "fmu substeps").value_or(1);
  if (const auto e = n["event_tolerance"]) {
    const auto v = r.number(e, "fmu event_tolerance");
    if (v && !(*v > 0.0)) r.error(e, "fmu event_tolerance must be a positive time in seconds");
    else if (v) f.event_tolerance_s = *v;
  }
  if (const auto i = n["instance"]) f.instance = r.scalar(i, "fmu instance").value_or("");
  if (const auto l = n["logging"]) {
    const auto v = r.scalar(l, "fmu logging").value_or("false");
    if (v != "true" && v != "false") r.error(l, "fmu logging must be true or false");
    f.logging = v == "true";
  }
}

}  // namespace cadmus::scenario
