// rampart.Feature and rampart.Features, the sequence Characterization.features (features.hpp).
//
// Written against the CPython C API (PyType_FromSpec, tp_getset) rather than pybind11: a
// characterization has hundreds to thousands of features, each found in a few microseconds of
// search, and a script reads them one by one. Through pybind11 each attribute read goes through its
// function dispatcher (argument conversion, overload resolution: a few hundred nanoseconds) and
// each feature object made with a keep-alive registers itself in pybind11's internal tables; a C
// getter is a direct call, and a Feature costs one small allocation when it is read. Nothing is
// converted when characterize() returns.
#include "features.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <new>
#include <utility>

#include "rampart/common/units.hpp"

namespace rampart::python {

namespace {

/** The sequence: the features, shared with the Characterization that made it. */
struct FeaturesObject {
  PyObject_HEAD FeaturesPtr owner;
};

/** One feature: a pointer into its sequence's vector, and a reference to that sequence (which
 * keeps the vector alive). */
struct FeatureObject {
  PyObject_HEAD PyObject* features;  ///< the FeaturesObject holding *feature
  const characterize::Feature* feature;
};

PyTypeObject* features_type = nullptr;
PyTypeObject* feature_type = nullptr;

const characterize::Feature& F(PyObject* self) {
  return *reinterpret_cast<FeatureObject*>(self)->feature;
}

/** Runs @p make (which may throw pybind11's or rampart's exceptions) for a C slot: the Python
 * error set and nullptr on failure. */
template <class Make>
PyObject* Guarded(Make make) {
  try {
    return make();
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const std::bad_alloc&) {
    PyErr_NoMemory();
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
  return nullptr;
}

PyObject* Pair(PyObject* a, PyObject* b) {
  if (a == nullptr || b == nullptr) {
    Py_XDECREF(a);
    Py_XDECREF(b);
    return nullptr;
  }
  PyObject* t = PyTuple_New(2);
  if (t == nullptr) {
    Py_DECREF(a);
    Py_DECREF(b);
    return nullptr;
  }
  PyTuple_SET_ITEM(t, 0, a);
  PyTuple_SET_ITEM(t, 1, b);
  return t;
}

PyObject* XY(const Position2& p) {
  return Pair(PyFloat_FromDouble(p.x()), PyFloat_FromDouble(p.y()));
}

PyObject* PoseTuple(const Pose2& p) {
  PyObject* x = PyFloat_FromDouble(p.x());
  PyObject* y = PyFloat_FromDouble(p.y());
  PyObject* yaw = PyFloat_FromDouble(p.yaw());
  PyObject* t = x && y && yaw ? PyTuple_New(3) : nullptr;
  if (t == nullptr) {
    Py_XDECREF(x);
    Py_XDECREF(y);
    Py_XDECREF(yaw);
    return nullptr;
  }
  PyTuple_SET_ITEM(t, 0, x);
  PyTuple_SET_ITEM(t, 1, y);
  PyTuple_SET_ITEM(t, 2, yaw);
  return t;
}

// ---- Feature ----

void FeatureDealloc(PyObject* self) {
  PyTypeObject* type = Py_TYPE(self);
  Py_DECREF(reinterpret_cast<FeatureObject*>(self)->features);
  type->tp_free(self);
  Py_DECREF(type);  // a heap type: its instances hold a reference to it
}

PyObject* NoNew(PyTypeObject* type, PyObject*, PyObject*) {
  PyErr_Format(PyExc_TypeError, "cannot create '%s' instances: characterize() makes them",
               type->tp_name);
  return nullptr;
}

PyObject* GetTemplate(PyObject* self, void*) {
  const std::string& s = F(self).template_name;
  return PyUnicode_FromStringAndSize(s.data(), static_cast<Py_ssize_t>(s.size()));
}
PyObject* GetTemplateIndex(PyObject* self, void*) {
  return PyLong_FromLong(F(self).template_index);
}
PyObject* GetPose(PyObject* self, void*) { return PoseTuple(F(self).pose); }
PyObject* GetScore(PyObject* self, void*) { return PyFloat_FromDouble(F(self).score); }
PyObject* GetLogLikelihood(PyObject* self, void*) {
  return PyFloat_FromDouble(F(self).log_likelihood);
}
PyObject* GetRegions(PyObject* self, void*) {
  return Pair(PyLong_FromLong(F(self).first_region), PyLong_FromLong(F(self).second_region));
}
PyObject* GetEnds(PyObject* self, void*) {
  return Pair(XY(F(self).first_end_m), XY(F(self).second_end_m));
}
PyObject* GetOrientation(PyObject* self, void*) { return PyLong_FromLong(F(self).orientation); }
PyObject* GetTemplateYaw(PyObject* self, void*) {
  return PyFloat_FromDouble(F(self).template_yaw_rad);
}
PyObject* GetAnchor(PyObject* self, void*) {
  return Pair(PyLong_FromLong(F(self).anchor.x()), PyLong_FromLong(F(self).anchor.y()));
}
PyObject* GetRefined(PyObject* self, void*) {
  return Guarded([&] { return RefinedToDict(F(self).refined).release().ptr(); });
}

PyObject* FeatureRepr(PyObject* self) {
  return Guarded([&] {
    const characterize::Feature& f = F(self);
    const std::string s = fmt::format(
        "<rampart.Feature {} at ({:.3f}, {:.3f}) yaw {:.0f} deg, score {:.3f}, regions {} -> {}>",
        f.template_name, f.pose.x(), f.pose.y(), f.pose.yaw() * 180 / kPi, f.score, f.first_region,
        f.second_region);
    return PyUnicode_FromStringAndSize(s.data(), static_cast<Py_ssize_t>(s.size()));
  });
}

/** Two Feature objects are equal when they read the same feature of the same result (as the
 * elements of a list would be the same object): `f in c.features`, dict keys. */
PyObject* FeatureCompare(PyObject* a, PyObject* b, int op) {
  if ((op != Py_EQ && op != Py_NE) || Py_TYPE(b) != feature_type) Py_RETURN_NOTIMPLEMENTED;
  const bool same = &F(a) == &F(b);
  return PyBool_FromLong((op == Py_EQ) == same);
}

Py_hash_t FeatureHash(PyObject* self) {
  const auto h = static_cast<Py_hash_t>(reinterpret_cast<std::uintptr_t>(&F(self)) >> 3);
  return h == -1 ? -2 : h;
}

PyGetSetDef feature_getset[] = {
    {"template", GetTemplate, nullptr, "name of the template matched", nullptr},
    {"template_index", GetTemplateIndex, nullptr, "index into Characterization.templates", nullptr},
    {"pose", GetPose, nullptr,
     "(x, y, yaw): the template centre, metres, and the direction from the first end to the "
     "second, radians",
     nullptr},
    {"score", GetScore, nullptr, "P^(1/M), the geometric mean of the cell likelihoods", nullptr},
    {"log_likelihood", GetLogLikelihood, nullptr, "log P", nullptr},
    {"regions", GetRegions, nullptr, "(first, second): the region ids under the two ends", nullptr},
    {"ends", GetEnds, nullptr,
     "((x, y) of the first end, (x, y) of the second), metres (centres of the cells under them)",
     nullptr},
    {"orientation", GetOrientation, nullptr, "index of the orientation grid", nullptr},
    {"template_yaw", GetTemplateYaw, nullptr, "yaw of the template body x axis, radians", nullptr},
    {"anchor", GetAnchor, nullptr, "(ix, iy): the map cell under the template centre", nullptr},
    {"refined", GetRefined, nullptr,
     "the sub-cell pose: {'status', 'ok', 'pose', 'template_yaw', 'log_likelihood', "
     "'edge_points', 'edge_rms_m'}",
     nullptr},
    {nullptr, nullptr, nullptr, nullptr, nullptr}};

PyType_Slot feature_slots[] = {
    {Py_tp_doc, const_cast<char*>(
                    "One accepted feature pose: a place where a structure would link two regions "
                    "(read-only; an element of Characterization.features)")},
    {Py_tp_dealloc, reinterpret_cast<void*>(FeatureDealloc)},
    {Py_tp_new, reinterpret_cast<void*>(NoNew)},
    {Py_tp_getset, feature_getset},
    {Py_tp_repr, reinterpret_cast<void*>(FeatureRepr)},
    {Py_tp_richcompare, reinterpret_cast<void*>(FeatureCompare)},
    {Py_tp_hash, reinterpret_cast<void*>(FeatureHash)},
    {0, nullptr}};

PyType_Spec feature_spec = {"rampart._rampart.Feature", sizeof(FeatureObject), 0,
                            Py_TPFLAGS_DEFAULT, feature_slots};

// ---- Features ----

const characterize::Characterization& C(PyObject* self) {
  return *reinterpret_cast<FeaturesObject*>(self)->owner;
}

void FeaturesDealloc(PyObject* self) {
  PyTypeObject* type = Py_TYPE(self);
  reinterpret_cast<FeaturesObject*>(self)->owner.~FeaturesPtr();
  type->tp_free(self);
  Py_DECREF(type);
}

Py_ssize_t FeaturesLength(PyObject* self) {
  return static_cast<Py_ssize_t>(C(self).features.size());
}

/** Feature @p i (0 <= i < length). */
PyObject* MakeFeature(PyObject* self, Py_ssize_t i) {
  auto* f = PyObject_New(FeatureObject, feature_type);
  if (f == nullptr) return nullptr;
  Py_INCREF(self);
  f->features = self;
  f->feature = &C(self).features[static_cast<std::size_t>(i)];
  return reinterpret_cast<PyObject*>(f);
}

/** sq_item: also what iteration calls (i from 0 until IndexError); negative i already adjusted. */
PyObject* FeaturesItem(PyObject* self, Py_ssize_t i) {
  if (i < 0 || i >= FeaturesLength(self)) {
    PyErr_SetString(PyExc_IndexError, "feature index out of range");
    return nullptr;
  }
  return MakeFeature(self, i);
}

/** [i] and [a:b:c] (a list of Feature). */
PyObject* FeaturesSubscript(PyObject* self, PyObject* key) {
  return SequenceSubscript(self, key, FeaturesLength(self), FeaturesItem, "feature");
}

PyObject* FeaturesRepr(PyObject* self) {
  return PyUnicode_FromFormat("<rampart.Features: %zd features>", FeaturesLength(self));
}

PyType_Slot features_slots[] = {
    {Py_tp_doc, const_cast<char*>(
                    "Characterization.features: the features in canonical order (template, "
                    "anchor iy, anchor ix, orientation), a read-only sequence (len, [i], slices, "
                    "iteration) whose Feature objects are made as they are read")},
    {Py_tp_dealloc, reinterpret_cast<void*>(FeaturesDealloc)},
    {Py_tp_new, reinterpret_cast<void*>(NoNew)},
    {Py_sq_length, reinterpret_cast<void*>(FeaturesLength)},
    {Py_sq_item, reinterpret_cast<void*>(FeaturesItem)},
    {Py_mp_length, reinterpret_cast<void*>(FeaturesLength)},
    {Py_mp_subscript, reinterpret_cast<void*>(FeaturesSubscript)},
    {Py_tp_repr, reinterpret_cast<void*>(FeaturesRepr)},
    {0, nullptr}};

PyType_Spec features_spec = {"rampart._rampart.Features", sizeof(FeaturesObject), 0,
                             Py_TPFLAGS_DEFAULT, features_slots};

}  // namespace

PyObject* SequenceSubscript(PyObject* self, PyObject* key, Py_ssize_t length,
                            PyObject* (*item)(PyObject*, Py_ssize_t), const char* what) {
  if (PySlice_Check(key)) {
    Py_ssize_t start = 0, stop = 0, step = 0;
    if (PySlice_Unpack(key, &start, &stop, &step) < 0) return nullptr;
    const Py_ssize_t n = PySlice_AdjustIndices(length, &start, &stop, step);
    PyObject* l = PyList_New(n);
    if (l == nullptr) return nullptr;
    for (Py_ssize_t k = 0, i = start; k < n; ++k, i += step) {
      PyObject* e = item(self, i);
      if (e == nullptr) {
        Py_DECREF(l);
        return nullptr;
      }
      PyList_SET_ITEM(l, k, e);
    }
    return l;
  }
  if (!PyIndex_Check(key)) {
    PyErr_Format(PyExc_TypeError, "%s indices must be integers or slices, not %.200s", what,
                 Py_TYPE(key)->tp_name);
    return nullptr;
  }
  Py_ssize_t i = PyNumber_AsSsize_t(key, PyExc_IndexError);
  if (i == -1 && PyErr_Occurred()) return nullptr;
  if (i < 0) i += length;
  return item(self, i);
}

py::dict RefinedToDict(const characterize::RefinedPose& r) {
  py::dict d;
  d["status"] = characterize::ToString(r.status);
  d["ok"] = r.ok();
  PyObject* pose = PoseTuple(r.pose);
  if (pose == nullptr) throw py::error_already_set();
  d["pose"] = py::reinterpret_steal<py::object>(pose);
  d["template_yaw"] = r.template_yaw_rad;
  d["log_likelihood"] = r.log_likelihood;
  d["edge_points"] = r.edge_points;
  d["edge_rms_m"] = r.edge_rms_m;
  return d;
}

py::object MakeFeatures(FeaturesPtr owner) {
  auto* s = PyObject_New(FeaturesObject, features_type);
  if (s == nullptr) throw py::error_already_set();
  new (&s->owner) FeaturesPtr(std::move(owner));
  return py::reinterpret_steal<py::object>(reinterpret_cast<PyObject*>(s));
}

void AddFeatureTypes(py::module_& m) {
  feature_type = reinterpret_cast<PyTypeObject*>(PyType_FromSpec(&feature_spec));
  if (feature_type == nullptr) throw py::error_already_set();
  features_type = reinterpret_cast<PyTypeObject*>(PyType_FromSpec(&features_spec));
  if (features_type == nullptr) throw py::error_already_set();
  // the module holds a reference to each, and the pointers above one of their own (kept for the
  // life of the interpreter, as pybind11 keeps its types)
  m.attr("Feature") = py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject*>(feature_type));
  m.attr("Features") =
      py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject*>(features_type));
}

}  // namespace rampart::python
