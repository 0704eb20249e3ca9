// cadmus.read_recording: a binary log (whichever run wrote it, killed or not)
// as one numpy array, a record per row, time_s first, with the columns' names
// and units, and its events as a list (docs/recording.md, docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cadmus/record/log_reader.hpp"

namespace cadmus::python {
namespace {

namespace fs = std::filesystem;

struct LoggedEvent {
  std::int64_t step = 0;
  double time_s = 0.0;
  std::string kind;  // "scenario_event", "set_variable", ...
  std::string text;  // as the CSV's event column and the report say it
  double value = 0.0;
  int register_id = -1;
};

struct Recording {
  std::string path;
  py::array_t<double> data;
  std::vector<std::string> names, units, kinds;
  std::vector<LoggedEvent> events;
  std::string plant, scenario, tail_problem;
  std::uint64_t seed = 0, record_every = 1, ignored_bytes = 0;
  double step_s = 0.0;
  std::int64_t start_unix_ns = 0;
  bool complete = false;
  py::object records_lost = py::none();  // from the end marker; None when the run did not close the log

  [[nodiscard]] std::size_t index(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return i;
    }
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw py::key_error("the recording " + path + " has no column '" + name + "'; it has " + known);
  }
  [[nodiscard]] py::array column(const std::string& name) const {
    const auto i = static_cast<py::ssize_t>(index(name));
    // A view into the table: no copy, and it keeps the table alive.
    return data[py::make_tuple(py::slice(py::none(), py::none(), py::none()), i)];
  }
};

const char* kind_name(run::EventKind k) {
  switch (k) {
    case run::EventKind::scenario_event: return "scenario_event";
    case run::EventKind::set_variable: return "set_variable";
    case run::EventKind::offset_variable: return "offset_variable";
    case run::EventKind::scale_disturbance: return "scale_disturbance";
    case run::EventKind::sensor_fault: return "sensor_fault";
    case run::EventKind::pause: return "pause";
    case run::EventKind::resume: return "resume";
    case run::EventKind::stop: return "stop";
  }
  return "?";
}

// A run asked to record "run.csv" (or .mat, .dat) keeps its binary log beside it as run.csv.cadlog.
fs::path log_of(const fs::path& path) {
  if (path.extension() == ".cadlog" || !fs::exists(fs::path(path.string() + ".cadlog"))) return path;
  return path.string() + ".cadlog";
}

Recording read(const fs::path& asked) {
  const fs::path path = log_of(asked);
  std::optional<record::LogReader> reader;
  {
    py::gil_scoped_release release;  // a long log takes a while
    reader.emplace(path);
  }
  Recording r;
  const auto& h = reader->header();
  r.path = path.string();
  r.names.push_back("time_s");
  r.units.push_back("s");
  r.kinds.push_back("time");
  for (const auto& c : h.layout.columns) {
    r.names.push_back(c.name);
    r.units.push_back(c.unit);
    r.kinds.push_back(std::string(plant::to_string(c.kind)));
  }
  const auto rows = static_cast<py::ssize_t>(reader->record_count());
  const auto cols = static_cast<py::ssize_t>(reader->record_size());
  r.data = py::array_t<double>({rows, cols});
  std::copy(reader->records().begin(), reader->records().end(), r.data.mutable_data());
  for (const auto& e : reader->events()) {
    r.events.push_back({e.step, e.time_s, kind_name(e.kind), run::describe(e, h.layout, h.variables), e.value,
                        e.register_id});
  }
  r.plant = h.layout.plant_name;
  r.scenario = h.layout.scenario_file;
  r.seed = h.layout.seed;
  r.step_s = h.layout.step_s;
  r.record_every = h.record_every;
  r.start_unix_ns = h.start_unix_ns;
  r.complete = reader->complete();
  r.ignored_bytes = reader->ignored_bytes();
  r.tail_problem = reader->tail_problem();
  if (reader->end()) r.records_lost = py::int_(reader->end()->records_lost);
  return r;
}

}  // namespace

void bind_recording(py::module_& m) {
  py::class_<LoggedEvent>(m, "LoggedEvent", "An event in a recording: before step `step`, at `time_s`.")
      .def_readonly("step", &LoggedEvent::step)
      .def_readonly("time_s", &LoggedEvent::time_s)
      .def_readonly("kind", &LoggedEvent::kind)
      .def_readonly("text", &LoggedEvent::text)
      .def_readonly("value", &LoggedEvent::value)
      .def_readonly("register_id", &LoggedEvent::register_id)
      .def("__repr__", [](const LoggedEvent& e) {
        return "<LoggedEvent step=" + std::to_string(e.step) + " " + e.kind + ": " + e.text + ">";
      });
  py::class_<Recording>(m, "Recording", "A binary log read back: rec['omega'], rec.time, rec.data, rec.events.")
      .def_readonly("path", &Recording::path)
      .def_readonly("data", &Recording::data, "Every record, one a row: time_s first, then the columns.")
      .def_readonly("names", &Recording::names, "The name of each column of data, 'time_s' first.")
      .def_readonly("units", &Recording::units, "The unit of each column of data.")
      .def_readonly("kinds", &Recording::kinds, "The kind of each column's variable (state, input, ...).")
      .def_readonly("events", &Recording::events)
      .def_readonly("plant", &Recording::plant)
      .def_readonly("scenario", &Recording::scenario)
      .def_readonly("seed", &Recording::seed)
      .def_readonly("step_s", &Recording::step_s)
      .def_readonly("record_every", &Recording::record_every)
      .def_readonly("start_unix_ns", &Recording::start_unix_ns)
      .def_readonly("complete", &Recording::complete, "Closed cleanly: the end marker read, nothing after it.")
      .def_readonly("ignored_bytes", &Recording::ignored_bytes)
      .def_readonly("tail_problem", &Recording::tail_problem)
      .def_readonly("records_lost", &Recording::records_lost)
      .def_property_readonly("time", [](const Recording& r) { return r.column("time_s"); })
      .def("__getitem__", &Recording::column, py::arg("name"), "One column as a numpy array (a view).")
      .def("__contains__", [](const Recording& r, const std::string& name) {
        return std::find(r.names.begin(), r.names.end(), name) != r.names.end();
      })
      .def("unit", [](const Recording& r, const std::string& name) { return r.units[r.index(name)]; })
      .def("__len__", [](const Recording& r) { return r.data.shape(0); })
      .def("__repr__", [](const Recording& r) {
        return "<Recording " + r.path + ": " + std::to_string(r.data.shape(0)) + " records of " +
               std::to_string(r.names.size()) + " columns, " + std::to_string(r.events.size()) + " events>";
      });
  m.def("read_recording", [](const fs::path& path) { return read(path); }, py::arg("path"),
        "Reads a binary log (a .cadlog, or the recording a run asked for: run.csv reads run.csv.cadlog).");
}

}  // namespace cadmus::python
