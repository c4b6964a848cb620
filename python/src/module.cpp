// The extension module flythrough._flythrough (bindings.h) and its exception types.
#include "bindings.h"

#include <nanobind/stl/string.h>

#include <filesystem>

namespace flythrough::python {

namespace {

// Owned by the module for the life of the process (exception types are never freed).
PyObject* error_type = nullptr;
PyObject* input_error_type = nullptr;
PyObject* missing_file_type = nullptr;
PyObject* render_error_type = nullptr;

PyObject* new_type(nb::module_& m, const char* name, const char* doc, std::vector<PyObject*> bases) {
  nb::object tuple = nb::steal(PyTuple_New(Py_ssize_t(bases.size())));
  for (size_t i = 0; i < bases.size(); ++i) {
    Py_INCREF(bases[i]);
    PyTuple_SET_ITEM(tuple.ptr(), Py_ssize_t(i), bases[i]);
  }
  const std::string qualified = std::string("flythrough.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, tuple.ptr(), nullptr);
  if (type == nullptr) throw nb::python_error();
  m.attr(name) = nb::handle(type);
  return type;
}

bool names_missing_file(const Error& error) {
  if (error.file.empty()) return false;
  std::error_code ec;
  return !std::filesystem::exists(std::filesystem::symlink_status(error.file, ec));
}

}  // namespace

void raise(const Error& error, int exit_code, bool loading) {
  PyObject* type = exit_code == 1                         ? render_error_type
                   : loading && names_missing_file(error) ? missing_file_type
                                                          : input_error_type;
  const std::string line = "flythrough: " + error.message();
  nb::object exception = nb::steal(PyObject_CallOneArg(type, nb::str(line.c_str()).ptr()));
  if (!exception.is_valid()) throw nb::python_error();
  exception.attr("exit_code") = exit_code;
  exception.attr("file") = error.file;
  exception.attr("where") = error.where;
  exception.attr("what") = error.what;
  PyErr_SetObject(type, exception.ptr());
  throw nb::python_error();
}

void bind_errors(nb::module_& m) {
  error_type = new_type(m, "Error",
                        "A flythrough failure. str(e) is the CLI's one-line message; e.exit_code the CLI's exit "
                        "code (2 bad input, 1 runtime); e.file, e.where, e.what its parts.",
                        {PyExc_Exception});
  input_error_type = new_type(m, "InputError", "Bad input (the CLI's exit 2): an option, a scene or path file.",
                              {error_type, PyExc_ValueError});
  missing_file_type = new_type(m, "MissingFileError", "A named file does not exist (the CLI's exit 2).",
                               {input_error_type, PyExc_FileNotFoundError});
  render_error_type = new_type(m, "RenderError", "A runtime failure (the CLI's exit 1): GL context, readback.",
                               {error_type, PyExc_RuntimeError});
}

}  // namespace flythrough::python

NB_MODULE(_flythrough, m) {
  m.doc() = "flythrough's renderer and camera paths (the C++ side of the flythrough package; docs/python.md)";
  flythrough::python::bind_errors(m);
  flythrough::python::bind_scene_path(m);
  flythrough::python::bind_renderer(m);
}
