// cadmus.Session: one cadmus::Session, its long calls (open, step, run,
// run_until, finish) made with the GIL released and Ctrl-C turned into a clean
// end of the run (interrupt.hpp). Only pause(), stop(), status and progress may
// be called while another thread steps the session; anything else then is
// refused rather than racing the stepping thread.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cadmus/session.hpp"
#include "interrupt.hpp"

namespace cadmus::python {
namespace {

struct PySession {
  std::unique_ptr<std::atomic<bool>> interrupt = std::make_unique<std::atomic<bool>>(false);
  std::unique_ptr<std::atomic<bool>> busy = std::make_unique<std::atomic<bool>>(false);
  std::optional<Session> session;
  bool offline = false;  // the clock: an offline step owes no wait
};

// A call this short returns before a Ctrl-C would be felt anyway; it skips the
// signal handlers' swap (two system calls each way), which would cost more than
// the steps. Python's own handler still raises KeyboardInterrupt when it returns.
constexpr std::int64_t short_offline_call = 10000;

// Held for a call that touches the session's state; refuses a second one at the same time.
class Busy {
 public:
  Busy(PySession& p, const char* what) : busy_(*p.busy) {
    if (busy_.exchange(true)) {
      throw Error(ErrorCode::state_machine,
                  std::string(what) + ": the session is stepping in another thread (only pause() and stop() may be called meanwhile)");
    }
  }
  ~Busy() { busy_.store(false); }
  Busy(const Busy&) = delete;
  Busy& operator=(const Busy&) = delete;

 private:
  std::atomic<bool>& busy_;
};

Session& session_of(PySession& p) {
  if (!p.session) throw Error(ErrorCode::state_machine, "the session was not opened");
  return *p.session;
}

// `f` with the GIL released; a signal that arrives meanwhile ends the run
// cleanly and, when Python's handler raises (KeyboardInterrupt), the session
// is finished (its recording closed) before the exception goes on.
void blocking_void(PySession& p, const std::function<void()>& f, bool may_be_long = true) {
  std::optional<InterruptWatch> watch;
  if (may_be_long && in_main_thread()) watch.emplace(*p.interrupt);
  {
    py::gil_scoped_release release;
    f();
  }
  watch.reset();
  if (PyErr_CheckSignals() != 0) {
    py::error_already_set raised;
    if (p.session) {
      py::gil_scoped_release release;
      try {
        p.session->finish();
      } catch (...) {  // the signal's exception is the one to raise
      }
    }
    throw raised;
  }
}

template <class F>
auto blocking(PySession& p, F&& f, bool may_be_long = true) -> decltype(f()) {
  if constexpr (std::is_void_v<decltype(f())>) {
    blocking_void(p, f, may_be_long);
  } else {
    std::optional<decltype(f())> result;
    blocking_void(p, [&] { result.emplace(f()); }, may_be_long);
    return std::move(*result);
  }
}

std::vector<std::string> assignments(const py::object& sets) {
  std::vector<std::string> out;
  if (sets.is_none()) return out;
  if (py::isinstance<py::dict>(sets)) {
    for (auto [name, value] : sets.cast<py::dict>()) {
      // repr of a float: the shortest text that reads back as the same double
      out.push_back(py::str(name).cast<std::string>() + "=" + py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>());
    }
    return out;
  }
  if (py::isinstance<py::str>(sets)) return {sets.cast<std::string>()};
  for (auto item : sets) out.push_back(py::str(item).cast<std::string>());
  return out;
}

SessionOptions options_from(PySession& p, py::kwargs kwargs) {
  SessionOptions o;
  for (auto [key, value] : kwargs) {
    const auto k = key.cast<std::string>();
    if (value.is_none()) continue;
    if (k == "duration") o.duration_s = value.cast<double>();
    else if (k == "record") o.record = py::str(value).cast<std::string>();
    else if (k == "seed") o.seed = value.cast<std::uint64_t>();
    else if (k == "sets") o.sets = assignments(py::reinterpret_borrow<py::object>(value));
    else if (k == "monitor") o.monitor = value.cast<bool>();
    else if (k == "monitor_port") o.monitor_port = value.cast<int>();
    else if (k == "pace") o.pace = value.cast<double>();
    else if (k == "clock") o.clock = value.cast<std::string>();
    else if (k == "controller") {
      o.controller = py::isinstance<py::str>(value) ? std::vector<std::string>{value.cast<std::string>()}
                                                      : value.cast<std::vector<std::string>>();
    } else if (k == "controller_folder") o.controller_folder = py::str(value).cast<std::string>();
    else if (k == "controller_output") o.controller_output = py::str(value).cast<std::string>();
    else if (k == "as_file") o.as_file = py::str(value).cast<std::string>();
    else {
      throw py::type_error("unexpected keyword argument '" + k +
                           "': one of duration, record, seed, sets, monitor, monitor_port, pace, clock, "
                           "controller, controller_folder, controller_output" +
                           std::string(k == "plant_offline" ? " (open_plant() opens a plant alone)" : ""));
    }
  }
  o.interrupt = p.interrupt.get();
  return o;
}

std::unique_ptr<PySession> open_file(const std::filesystem::path& path, bool plant_offline, py::kwargs kwargs) {
  auto p = std::make_unique<PySession>();
  auto o = options_from(*p, std::move(kwargs));
  o.plant_offline = plant_offline;
  blocking(*p, [&] { p->session.emplace(Session::open(path, std::move(o))); });
  p->offline = p->session->clock() == "offline";
  return p;
}

std::unique_ptr<PySession> open_text(const std::string& yaml, const std::filesystem::path& folder, py::kwargs kwargs) {
  auto p = std::make_unique<PySession>();
  auto o = options_from(*p, std::move(kwargs));
  blocking(*p, [&] { p->session.emplace(Session::open_text(yaml, folder, std::move(o))); });
  p->offline = p->session->clock() == "offline";
  return p;
}

int register_of(Session& s, const py::object& which) {
  if (py::isinstance<py::int_>(which) && !py::isinstance<py::bool_>(which)) return which.cast<int>();
  if (py::isinstance<py::str>(which)) return s.sensor_register(which.cast<std::string>());
  throw py::type_error("register: a sensor register's id (int), or its name or variable (str), not " +
                       std::string(py::str(py::type::of(which).attr("__name__"))));
}

void bind_variable(py::module_& m) {
  py::class_<plant::VariableInfo>(m, "Variable", "A plant variable: its unit, kind, type, length and range.")
      .def_readonly("name", &plant::VariableInfo::name)
      .def_readonly("unit", &plant::VariableInfo::unit)
      .def_property_readonly("kind", [](const plant::VariableInfo& v) { return std::string(plant::to_string(v.kind)); })
      .def_property_readonly("type", [](const plant::VariableInfo& v) { return std::string(plant::to_string(v.type)); })
      .def_readonly("length", &plant::VariableInfo::length)
      .def_readonly("min", &plant::VariableInfo::min)
      .def_readonly("max", &plant::VariableInfo::max)
      .def("__repr__", [](const plant::VariableInfo& v) {
        return "<Variable " + v.name + " (" + std::string(plant::to_string(v.kind)) + (v.unit.empty() ? "" : ", " + v.unit) + ")>";
      });
  py::class_<Session::SensorRegister>(m, "SensorRegister", "A sensor register of the scenario, which fault() may falsify.")
      .def_readonly("id", &Session::SensorRegister::id)
      .def_readonly("name", &Session::SensorRegister::name)
      .def_readonly("variable", &Session::SensorRegister::variable)
      .def("__repr__", [](const Session::SensorRegister& r) {
        return "<SensorRegister " + std::to_string(r.id) + (r.name.empty() ? "" : " '" + r.name + "'") + ": " + r.variable + ">";
      });
}

using Cls = py::class_<PySession>;

void bind_lookups(Cls& c) {
  c.def_property_readonly("file", [](PySession& p) { return session_of(p).file().string(); })
      .def_property_readonly("variables", [](PySession& p) { return session_of(p).variables(); },
                             "Every plant variable (Variable objects).")
      .def("variable", [](PySession& p, const std::string& name) { return session_of(p).variable(name); },
           py::arg("name"), "A variable by name ('omega', 'taps[2]').")
      .def("get", [](PySession& p, const std::string& name) {
        Busy b(p, "get");
        return session_of(p).get(name);
      }, py::arg("name"))
      .def("__getitem__", [](PySession& p, const std::string& name) {
        Busy b(p, "get");
        return session_of(p).get(name);
      })
      .def_property_readonly("columns", [](PySession& p) {
        std::vector<std::string> names{"time_s"};
        for (const auto& col : session_of(p).layout().columns) names.push_back(col.name);
        return names;
      }, "What each record carries: time_s, then the recorded columns.")
      .def_property_readonly("sensor_registers", [](PySession& p) { return session_of(p).sensor_registers(); })
      .def_property_readonly("clock", [](PySession& p) { return session_of(p).clock(); })
      .def_property_readonly("monitor_url", [](PySession& p) { return session_of(p).monitor_url(); })
      .def_property_readonly("controller_device", [](PySession& p) { return session_of(p).controller_device(); })
      .def_property_readonly("link_port", [](PySession& p) { return session_of(p).link_port(); })
      .def_property_readonly("link_description", [](PySession& p) { return session_of(p).link_description(); })
      .def_property_readonly("connect_to", [](PySession& p) { return session_of(p).connect_to(); })
      .def_property_readonly("starts_controller", [](PySession& p) { return session_of(p).starts_controller(); })
      .def_property_readonly("start_timeout_s", [](PySession& p) { return session_of(p).start_timeout_s(); })
      .def_property_readonly("warnings", [](PySession& p) { return session_of(p).warnings(); });
}

void bind_changes(Cls& c) {
  c.def("set", [](PySession& p, const std::string& name, double value) {
        Busy b(p, "set");
        session_of(p).set(name, value);
      }, py::arg("name"), py::arg("value"))
      .def("__setitem__", [](PySession& p, const std::string& name, double value) {
        Busy b(p, "set");
        session_of(p).set(name, value);
      })
      .def("offset", [](PySession& p, const std::string& name, double delta) {
        Busy b(p, "offset");
        session_of(p).offset(name, delta);
      }, py::arg("name"), py::arg("delta"))
      .def("scale", [](PySession& p, const std::string& name, double factor) {
        Busy b(p, "scale");
        blocking(p, [&] { session_of(p).scale_disturbance(name, factor); });  // may start the run
      }, py::arg("name"), py::arg("factor"))
      .def("fault", [](PySession& p, const py::object& sensor, const std::string& kind, double value) {
        Busy b(p, "fault");
        auto& s = session_of(p);
        const int id = register_of(s, sensor);
        blocking(p, [&] { s.sensor_fault(id, kind, value); });  // may start the run
      }, py::arg("register"), py::arg("kind"), py::arg("value") = 0.0);
}

void bind_stepping(Cls& c) {
  c.def("start", [](PySession& p) {
        Busy b(p, "start");
        blocking(p, [&] { session_of(p).start(); });
      })
      .def("step", [](PySession& p, std::int64_t periods) {
        Busy b(p, "step");
        auto& s = session_of(p);
        return blocking(p, [&] { return s.step(periods); }, !(p.offline && periods <= short_offline_call));
      }, py::arg("periods") = 1)
      .def("run", [](PySession& p) {
        Busy b(p, "run");
        auto& s = session_of(p);
        return blocking(p, [&] { return s.run(); });
      })
      .def("run_until", [](PySession& p, const std::string& condition) {
        Busy b(p, "run_until");
        auto& s = session_of(p);
        return blocking(p, [&] { return s.run_until(condition); });
      }, py::arg("condition"))
      .def("pause", [](PySession& p) { session_of(p).pause(); })
      .def("stop", [](PySession& p) { session_of(p).stop(); })
      .def_property_readonly("status", [](PySession& p) { return session_of(p).status(); })
      .def_property_readonly("progress", [](PySession& p) {
        const auto g = session_of(p).progress();
        py::dict d;
        d["steps"] = g.steps;
        d["simulated_s"] = g.simulated_s;
        d["wall_s"] = g.wall_s;
        d["duration_s"] = g.duration_s;
        return d;
      }, "From any thread: steps, simulated_s, wall_s, duration_s (0: until a condition).")
      .def_property_readonly("steps", [](PySession& p) { return session_of(p).steps(); })
      .def_property_readonly("time_s", [](PySession& p) { return session_of(p).time_s(); });
}

void bind_end(Cls& c) {
  c.def("finish", [](PySession& p) -> const run::RunReport& {
        Busy b(p, "finish");
        auto& s = session_of(p);
        blocking(p, [&] { (void)s.finish(); });
        return s.report();
      }, py::return_value_policy::reference_internal)
      .def_property_readonly("report", [](PySession& p) -> const run::RunReport& { return session_of(p).report(); },
                             py::return_value_policy::reference_internal)
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](PySession& p, py::object, py::object, py::object) {
        Busy b(p, "finish");
        if (p.session) blocking(p, [&] { (void)p.session->finish(); });
        return false;
      });
}

}  // namespace

void bind_session(py::module_& m) {
  remember_main_thread(py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>());
  bind_variable(m);
  Cls c(m, "Session", "One run: open, step, run, observe and change, finish (docs/python.md).");
  bind_lookups(c);
  bind_changes(c);
  bind_stepping(c);
  bind_end(c);
  m.def("open", [](const std::filesystem::path& path, py::kwargs kwargs) { return open_file(path, false, std::move(kwargs)); },
        py::arg("path"), "Opens a scenario file; keyword arguments override it (docs/python.md).");
  m.def("open_plant", [](const std::filesystem::path& path, py::kwargs kwargs) { return open_file(path, true, std::move(kwargs)); },
        py::arg("path"), "Opens a plant file alone, offline, every variable recorded.");
  m.def("open_text", [](const std::string& yaml, const std::filesystem::path& folder, py::kwargs kwargs) {
        return open_text(yaml, folder, std::move(kwargs));
      }, py::arg("yaml"), py::arg("folder") = std::filesystem::path("."), "Opens a scenario written in memory; paths in it are from `folder`.");
}

}  // namespace cadmus::python
