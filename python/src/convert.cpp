// JSON to Python, errors to Python exceptions, argument checks, Ctrl-C (bindings.hpp).
#include <cmath>
#include <cstdint>
#include <exception>
#include <regex>

#include "bindings.hpp"
#include "rampart/common/error.hpp"

namespace rampart::python {

namespace {

template <class Json>
py::object JsonToPython(const Json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.template get_ref<const std::string&>());
    case nlohmann::json::value_t::binary: {
      const auto& b = j.get_binary();
      return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
    }
    case nlohmann::json::value_t::array: {
      py::list l(j.size());
      std::size_t i = 0;
      for (const auto& x : j) l[i++] = JsonToPython(x);
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it)
        d[py::str(it.key())] = JsonToPython(it.value());
      return d;
    }
  }
  return py::none();
}

// The classes of rampart/errors.py, imported once when the extension loads (kept for the life of
// the interpreter, as pybind11 keeps its own exception types).
PyObject* input_error_type = nullptr;
PyObject* internal_error_type = nullptr;

py::object OrNone(const std::string& s) { return s.empty() ? py::none() : py::object(py::str(s)); }
py::object OrNone(int v) { return v > 0 ? py::object(py::int_(v)) : py::none(); }

void Raise(PyObject* type, const std::string& text, const std::string& message,
           const std::string& file, int line, int column) {
  py::object e = py::reinterpret_borrow<py::object>(type)(text, message, OrNone(file), OrNone(line),
                                                          OrNone(column));
  PyErr_SetObject(type, e.ptr());
}

}  // namespace

py::object ToPython(const nlohmann::json& j) { return JsonToPython(j); }
py::object ToPython(const nlohmann::ordered_json& j) { return JsonToPython(j); }

void RegisterErrors() {
  py::module_ errors = py::module_::import("rampart.errors");
  input_error_type = py::object(errors.attr("InputError")).release().ptr();
  internal_error_type = py::object(errors.attr("InternalError")).release().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      Raise(input_error_type, e.what(), e.problem(), e.where().source, e.where().line,
            e.where().column);
    } catch (const InternalError& e) {
      // RAMPART_DEMAND's message: "rampart internal error: (cond) failed at FILE:LINE[: detail]"
      const std::string text = e.what();
      static const std::regex at(R"( failed at (\S+):(\d+))");
      std::smatch where;
      if (std::regex_search(text, where, at)) {
        Raise(internal_error_type, text, text, where[1].str(), std::stoi(where[2].str()), 0);
      } else {
        Raise(internal_error_type, text, text, "", 0, 0);
      }
    }
  });
}

void RequireFinitePositive(double value, const char* argument) {
  RAMPART_THROW_IF(!std::isfinite(value) || value <= 0, SourceLocation{argument},
                   "must be a finite positive number, got {}", value);
}

void RequireFinite(double value, const char* argument) {
  RAMPART_THROW_IF(!std::isfinite(value), SourceLocation{argument},
                   "must be a finite number, got {}", value);
}

std::filesystem::path PathArgument(const py::handle& value, const char* argument) {
  if (py::isinstance<py::str>(value)) return std::filesystem::path(value.cast<std::string>());
  const py::module_ os = py::module_::import("os");
  if (py::isinstance(value, os.attr("PathLike"))) {
    return std::filesystem::path(os.attr("fsdecode")(value).cast<std::string>());
  }
  throw py::type_error(fmt::format("{}: expected a path (str or os.PathLike), got {}", argument,
                                   py::str(value.get_type().attr("__name__")).cast<std::string>()));
}

std::vector<std::filesystem::path> PathsArgument(const py::handle& value, const char* argument) {
  std::vector<std::filesystem::path> out;
  if (value.is_none()) return out;
  if (py::isinstance<py::str>(value) ||
      py::isinstance(value, py::module_::import("os").attr("PathLike"))) {
    out.push_back(PathArgument(value, argument));
    return out;
  }
  if (!py::isinstance<py::sequence>(value)) {
    throw py::type_error(fmt::format("{}: expected a path or a list of paths", argument));
  }
  for (const py::handle item : value) out.push_back(PathArgument(item, argument));
  return out;
}

void SignalCheck::Check() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kPeriod) return;
  last_ = now;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw Interrupted{};
}

}  // namespace rampart::python
