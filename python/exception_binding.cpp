// hexproof.Error and its subclasses ParseError (path, line or byte offset) and InvalidMeshError
// (failed checks, report), and the translation of the C++ exceptions into them.
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "reference/mesh/errors.h"

namespace hexproof::python {
namespace {

// Created once at import; the module holds the references, these only borrow them.
PyObject* g_error = nullptr;
PyObject* g_parse_error = nullptr;
PyObject* g_invalid_mesh_error = nullptr;

PyObject* new_class(py::module_& m, const char* name, const char* doc, PyObject* base) {
  const std::string qualified = std::string("hexproof.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (cls == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(cls));
  return cls;
}

// Raises an instance of `cls` built from `message` with the given attributes set on it.
void raise_with(PyObject* cls, const std::string& message, const py::dict& attributes) {
  py::object error = py::reinterpret_borrow<py::object>(cls)(message);
  for (auto item : attributes) py::setattr(error, item.first, item.second);
  PyErr_SetObject(cls, error.ptr());
}

void raise_parse_error(const ParseError& e) {
  py::dict a;
  a["path"] = e.path();
  a["message"] = e.message();
  a["line"] = e.where() == ParseError::Where::kLine ? py::object(py::int_(e.position())) : py::object(py::none());
  a["offset"] = e.where() == ParseError::Where::kByte ? py::object(py::int_(e.position())) : py::object(py::none());
  raise_with(g_parse_error, e.what(), a);
}

}  // namespace

void bind_exceptions(py::module_& m) {
  g_error = new_class(m, "Error", "Base class of the errors hexproof raises.", PyExc_Exception);
  g_parse_error = new_class(m, "ParseError",
                            "A mesh file could not be read. Attributes: path, line (text formats, else None), "
                            "offset (byte offset in binary data, else None), message (the problem alone).",
                            g_error);
  g_invalid_mesh_error = new_class(m, "InvalidMeshError",
                                   "The mesh was read but cannot be processed. Attributes: checks (names of the "
                                   "failed validity checks, possibly empty), report (the analysis report that "
                                   "explains the refusal, or None).",
                                   g_error);
  // pybind11 takes a function pointer of exactly this signature, so the pointer is by value.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      raise_parse_error(e);
    } catch (const InvalidMesh& e) {
      py::dict a;
      a["checks"] = py::cast(e.checks);
      a["report"] = e.report;
      raise_with(g_invalid_mesh_error, e.message, a);
    } catch (const InvalidMeshError& e) {
      py::dict a;
      a["checks"] = py::list();
      a["report"] = py::none();
      raise_with(g_invalid_mesh_error, e.what(), a);
    }
  });
}

}  // namespace hexproof::python
