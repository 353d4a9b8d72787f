// The extension module rampart._rampart; python/rampart/__init__.py re-exports it (docs/python.md).
#include "bindings.hpp"
#include "rampart/config.hpp"

PYBIND11_MODULE(_rampart, m) {
  namespace py = pybind11;
  m.doc() = "rampart's C++ library from Python (docs/python.md); import the package rampart";
  m.attr("__version__") = RAMPART_VERSION;
  rampart::python::RegisterErrors();
  rampart::python::AddMaps(m);
  rampart::python::AddAnalysis(m);
  rampart::python::AddSynthesis(m);
  rampart::python::AddMissions(m);
  rampart::python::AddReference(m);
}
