// InputError as mog.InputError, a ValueError whose text is the CLI's message.

#include <exception>

#include "bindings.hpp"
#include "mog/model/input_error.hpp"

namespace mog::python {

namespace {

// mog.InputError with its parts, for `e`.
py::object error_instance(const py::handle& type, const InputError& e) {
  py::object instance = py::reinterpret_borrow<py::object>(type)(e.what());
  instance.attr("source") = e.source();
  instance.attr("path") = e.path();
  instance.attr("message") = e.message();
  return instance;
}

}  // namespace

void raise_input_error(const InputError& e) {
  const py::object type = py::module_::import("mog._mog").attr("InputError");
  const py::object instance = error_instance(type, e);
  PyErr_SetObject(type.ptr(), instance.ptr());
  throw py::error_already_set();
}

void bind_errors(py::module_& m) {
  static py::exception<InputError> error(m, "InputError", PyExc_ValueError);
  error.doc() =
      "Input that mog refuses (a ValueError). str(e) is the message the mog CLI prints after\n"
      "'mog: error: ', naming the file (or argument), the JSON path and the value. The parts\n"
      "are in e.source (file name, '<dict>', or an argument such as 'group'), e.path (a JSON\n"
      "path such as 'objects[2].pose[1]', may be empty) and e.message.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const py::object instance = error_instance(error.ptr(), e);
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });
}

}  // namespace mog::python
