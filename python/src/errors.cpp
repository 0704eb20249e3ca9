// cadmus::Error to the Python class of its code (cadmus/_errors.py), carrying
// the message as the command line prints it and every file:line:column
// diagnostic; anything else a C++ call throws becomes RuntimeError, never a crash.
#include <string>

#include "bindings.hpp"
#include "cadmus/error.hpp"

namespace cadmus::python {
namespace {

// The code's name as the C++ enum spells it: "validation", "state_machine", ...
const char* code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::invalid_argument: return "invalid_argument";
    case ErrorCode::improper_model: return "improper_model";
    case ErrorCode::size_mismatch: return "size_mismatch";
    case ErrorCode::file_not_found: return "file_not_found";
    case ErrorCode::parse: return "parse";
    case ErrorCode::validation: return "validation";
    case ErrorCode::compile: return "compile";
    case ErrorCode::load: return "load";
    case ErrorCode::abi_mismatch: return "abi_mismatch";
    case ErrorCode::link_open: return "link_open";
    case ErrorCode::bind: return "bind";
    case ErrorCode::non_finite_state: return "non_finite_state";
    case ErrorCode::controller_exit: return "controller_exit";
    case ErrorCode::io: return "io";
    case ErrorCode::model_refused: return "model_refused";
    case ErrorCode::state_machine: return "state_machine";
  }
  return "error";
}

void raise(const Error& e) {
  py::list diagnostics;
  for (const auto& d : e.diagnostics()) diagnostics.append(py::make_tuple(d.file, d.line, d.column, d.message));
  const auto errors = py::module_::import("cadmus._errors");
  const py::object instance = errors.attr("_from_cadmus")(code_name(e.code()), e.what(), diagnostics);
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(instance.ptr())), instance.ptr());
}

}  // namespace

void bind_errors(py::module_& /*m*/) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      try {
        raise(e);
      } catch (py::error_already_set& inner) {
        inner.restore();  // the translator's own failure, raised as it is
      }
    }
  });
}

}  // namespace cadmus::python
