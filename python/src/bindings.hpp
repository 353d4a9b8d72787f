// Shared pieces of the Python extension rampart._rampart (docs/python.md).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rampart::python {

namespace py = pybind11;

/** A JSON value as plain Python data: dict, list, str, int, float, bool, None. */
/** The mp_subscript of a read-only sequence type written in the CPython API: `[i]` (negative
 * counted from the end) is @p item (self, i), which checks the range; `[a:b:c]` is a list of those
 * items. @p what names the elements in the TypeError for another key ("feature"). */
PyObject* SequenceSubscript(PyObject* self, PyObject* key, Py_ssize_t length,
                            PyObject* (*item)(PyObject*, Py_ssize_t), const char* what);

py::object ToPython(const nlohmann::json& j);
py::object ToPython(const nlohmann::ordered_json& j);

/** Registers rampart.errors' classes as the translation of rampart::InputError and InternalError.
 */
void RegisterErrors();

/** Throws rampart::InputError naming @p argument unless @p value is finite and positive. */
void RequireFinitePositive(double value, const char* argument);
/** Throws rampart::InputError naming @p argument unless @p value is finite. */
void RequireFinite(double value, const char* argument);

/** A file argument: a str or an os.PathLike. @throws py::type_error naming @p argument. */
std::filesystem::path PathArgument(const py::handle& value, const char* argument);
/** None, one path, or a list of paths. @throws py::type_error naming @p argument. */
std::vector<std::filesystem::path> PathsArgument(const py::handle& value, const char* argument);

/**
 * Ctrl-C while rampart's C++ code runs with the GIL released. Check() may be called from the thread
 * that released the GIL, as often as convenient: at most every kPeriod it takes the GIL and asks
 * Python whether a signal arrived (PyErr_CheckSignals, which runs the Python handler; the default
 * one raises KeyboardInterrupt). If one did, Check() throws Interrupted and leaves the Python
 * exception set; the binding then rethrows it as py::error_already_set once it holds the GIL again.
 */
class SignalCheck {
 public:
  static constexpr std::chrono::milliseconds kPeriod{100};
  struct Interrupted {};
  void Check();

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

void AddMaps(py::module_& m);
void AddAnalysis(py::module_& m);
void AddSynthesis(py::module_& m);
void AddMissions(py::module_& m);
/** _Reference, the C++ side of python/bench/overhead.py. */
void AddReference(py::module_& m);

}  // namespace rampart::python
