// The parts of the `cadmus` Python module, one file each (docs/python.md).
#pragma once

#include <pybind11/pybind11.h>

namespace cadmus::python {

namespace py = pybind11;

void bind_errors(py::module_& m);     // cadmus::Error -> cadmus.Error and its subclasses
void bind_report(py::module_& m);     // RunStatus, RunReport and its parts
void bind_session(py::module_& m);    // cadmus.Session, cadmus.open, cadmus.open_text, cadmus.open_plant
void bind_recording(py::module_& m);  // cadmus.read_recording: the binary log as numpy arrays

}  // namespace cadmus::python
