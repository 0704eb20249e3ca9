// The `cadmus` extension module: the run API for Python (docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(_cadmus, m) {
  m.doc() = "Cadmus, the hardware-in-the-loop simulator: its run API (docs/python.md)";
  cadmus::python::bind_errors(m);
  cadmus::python::bind_report(m);
  cadmus::python::bind_session(m);
  cadmus::python::bind_recording(m);
}
