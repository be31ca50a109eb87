// diffloc's Python module: the entry point. See bindings.h for the conventions.
#include "core/error.h"
#include "python/bindings.h"

PYBIND11_MODULE(diffloc, m) {
  namespace py = pybind11;
  m.doc() =
      "diffloc: find a sound source the robot cannot see — the mesh's wedges, propagation paths "
      "(image sources + UTD), scenarios and their simulation, the front ends (doa) and the "
      "diffraction-aware localizer, as the diffloc command line runs them.";
  // Bad input is the caller's to fix: ValueError with the command line's message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const diffloc::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  diffloc::python::BindMesh(m);
  diffloc::python::BindScenario(m);
  diffloc::python::BindLocalizer(m);
  m.attr("__version__") = DIFFLOC_VERSION;
}
