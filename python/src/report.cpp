// What a run did, as Python objects: RunStatus and EventSource as enums, the
// RunReport's fields as read-only attributes, the link's and the registers'
// counters as dicts, the timing histograms with their percentiles.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cadmus/run/run_report.hpp"

namespace cadmus::python {
namespace {

using run::RunReport;

py::dict link_counters(const link::Link::Counters& c) {
  py::dict d;
  d["bytes_in"] = c.bytes_in;
  d["bytes_out"] = c.bytes_out;
  d["garbage_bytes"] = c.garbage_bytes;
  d["truncated_writes"] = c.truncated_writes;
  d["malformed_datagrams"] = c.malformed_datagrams;
  d["requests"] = c.requests;
  d["reads"] = c.reads;
  d["writes"] = c.writes;
  d["replies"] = c.replies;
  d["retries_answered"] = c.retries_answered;
  d["steps_requested"] = c.steps_requested;
  d["ignored_after_finish"] = c.ignored_after_finish;
  d["output_stalls"] = c.output_stalls;
  d["send_failures"] = c.send_failures;
  d["receive_errors"] = c.receive_errors;
  d["hangups"] = c.hangups;
  return d;
}

py::dict register_counters(const link::RegisterMap::Counters& c) {
  py::dict d;
  d["reads"] = c.reads;
  d["unmapped_reads"] = c.unmapped_reads;
  d["writes"] = c.writes;
  d["refused_writes"] = c.refused_writes;
  d["saturated_sensors"] = c.saturated_sensors;
  d["nonfinite_sensors"] = c.nonfinite_sensors;
  d["nonfinite_commands"] = c.nonfinite_commands;
  d["misdirected_sets"] = c.misdirected_sets;
  return d;
}

void bind_enums(py::module_& m) {
  py::enum_<run::RunStatus>(m, "RunStatus", "How a run stands: running until it ends, then why it ended.")
      .value("running", run::RunStatus::running)
      .value("finished", run::RunStatus::finished)
      .value("stopped", run::RunStatus::stopped)
      .value("stalled", run::RunStatus::stalled)
      .value("failed", run::RunStatus::failed)
      .value("interrupted", run::RunStatus::interrupted);
  py::enum_<run::EventSource>(m, "EventSource", "Where an applied event came from.")
      .value("scenario", run::EventSource::scenario)
      .value("monitor", run::EventSource::monitor)
      .value("api", run::EventSource::api);
}

void bind_parts(py::module_& m) {
  py::class_<run::DurationHistogram>(m, "Timing", "Per-step durations in 100 ns bins, with percentiles.")
      .def_property_readonly("count", &run::DurationHistogram::count)
      .def_property_readonly("mean_ns", &run::DurationHistogram::mean_ns)
      .def_property_readonly("max_ns", &run::DurationHistogram::max_ns)
      .def_property_readonly("p50_ns", [](const run::DurationHistogram& h) { return h.quantile_ns(0.5); })
      .def_property_readonly("p99_ns", [](const run::DurationHistogram& h) { return h.quantile_ns(0.99); })
      .def_property_readonly("p999_ns", [](const run::DurationHistogram& h) { return h.quantile_ns(0.999); })
      .def("quantile_ns", &run::DurationHistogram::quantile_ns, py::arg("q"))
      .def("__repr__", [](const run::DurationHistogram& h) {
        return "<Timing count=" + std::to_string(h.count()) + " p50_ns=" + std::to_string(h.quantile_ns(0.5)) +
               " max_ns=" + std::to_string(h.max_ns()) + ">";
      });
  py::class_<run::AppliedEvent>(m, "AppliedEvent", "An event of the run: before step `step`, at `time_s`.")
      .def_readonly("step", &run::AppliedEvent::step)
      .def_readonly("time_s", &run::AppliedEvent::time_s)
      .def_readonly("source", &run::AppliedEvent::source)
      .def_readonly("text", &run::AppliedEvent::text)
      .def("__repr__", [](const run::AppliedEvent& e) {
        return "<AppliedEvent step=" + std::to_string(e.step) + " " + std::string(run::to_string(e.source)) +
               ": " + e.text + ">";
      });
  py::class_<run::ScoreValue>(m, "ScoreValue", "One figure of the scenario's score; value is NaN when no step counted.")
      .def_readonly("name", &run::ScoreValue::name)
      .def_readonly("unit", &run::ScoreValue::unit)
      .def_readonly("what", &run::ScoreValue::what)
      .def_readonly("value", &run::ScoreValue::value)
      .def("__repr__", [](const run::ScoreValue& s) {
        return "<ScoreValue " + s.name + " = " + std::to_string(s.value) + " " + s.unit + ">";
      });
  py::class_<run::RecordingReport>(m, "RecordingReport", "A file the run wrote, with what it wrote and lost.")
      .def_readonly("path", &run::RecordingReport::path)
      .def_readonly("format", &run::RecordingReport::format)
      .def_readonly("written", &run::RecordingReport::written)
      .def_readonly("lost", &run::RecordingReport::lost)
      .def_readonly("failure", &run::RecordingReport::failure);
}

void bind_run_report(py::module_& m) {
  py::class_<RunReport>(m, "RunReport", "What a run did (include/cadmus/run/run_report.hpp).")
      .def_readonly("status", &RunReport::status)
      .def_readonly("reason", &RunReport::reason)
      .def_readonly("steps", &RunReport::steps)
      .def_readonly("step_s", &RunReport::step_s)
      .def_readonly("simulated_s", &RunReport::simulated_s)
      .def_readonly("wall_s", &RunReport::wall_s)
      .def_readonly("clock", &RunReport::clock)
      .def_readonly("seed", &RunReport::seed)
      .def_readonly("compute", &RunReport::compute)
      .def_readonly("latency", &RunReport::latency)
      .def_readonly("overruns", &RunReport::overruns)
      .def_readonly("missed_periods", &RunReport::missed_periods)
      .def_readonly("overrun_policy", &RunReport::overrun_policy)
      .def_readonly("commands_applied", &RunReport::commands_applied)
      .def_readonly("commands_refused", &RunReport::commands_refused)
      .def_property_readonly("link", [](const RunReport& r) -> py::object {
        return r.link ? py::object(link_counters(*r.link)) : py::object(py::none());
      }, "The link's counters (a dict), or None without a link.")
      .def_readonly("link_name", &RunReport::link_name)
      .def_readonly("link_detail", &RunReport::link_detail)
      .def_property_readonly("registers", [](const RunReport& r) -> py::object {
        return r.registers ? py::object(register_counters(*r.registers)) : py::object(py::none());
      }, "The register map's counters (a dict), or None without a link.")
      .def_readonly("score", &RunReport::score)
      .def_property_readonly("score_values", [](const RunReport& r) {
        py::dict d;
        for (const auto& s : r.score) d[py::str(s.name)] = s.value;
        return d;
      }, "The score as {name: value}.")
      .def_readonly("events", &RunReport::events)
      .def_readonly("events_not_listed", &RunReport::events_not_listed)
      .def_readonly("warnings", &RunReport::warnings)
      .def_readonly("recordings", &RunReport::recordings)
      .def_readonly("controller", &RunReport::controller)
      .def_readonly("controller_ending", &RunReport::controller_ending)
      .def_property_readonly("lost_records", &RunReport::lost_records)
      .def("timing_json", [](const RunReport& r) { return run::timing_json(r); })
      .def("score_json", [](const RunReport& r) { return run::score_json(r); })
      .def("__repr__", [](const RunReport& r) {
        return "<RunReport " + std::string(run::to_string(r.status)) + (r.reason.empty() ? "" : " (" + r.reason + ")") +
               " after " + std::to_string(r.steps) + " steps>";
      });
}

}  // namespace

void bind_report(py::module_& m) {
  bind_enums(m);
  bind_parts(m);
  bind_run_report(m);
}

}  // namespace cadmus::python
