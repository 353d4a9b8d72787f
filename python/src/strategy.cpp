// rampart.StrategyStates, the sequence strategy['states'] of synth()'s result (strategy.hpp).
//
// Written against the CPython C API (PyType_FromSpec) rather than pybind11, for the same reason as
// Characterization.features (features.cpp): a strategy has from tens to millions of states, each
// extracted in microseconds of C++, and a script reads them one by one (or not at all). Nothing is
// converted when synth() returns; each state's dict is made when it is read, from the C++ strategy
// the sequence keeps alive, and freed when the script drops it.
#include "strategy.hpp"

#include <structmember.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

namespace rampart::python {

namespace {

/** What a sequence reads: the strategy and the specification that decodes its bits. */
struct StrategyData {
  std::shared_ptr<const synth::Specification> spec;
  std::shared_ptr<const synth::Strategy> strategy;
};

struct StatesObject {
  PyObject_HEAD const StrategyData* data;  ///< owned (deleted with the object)
  PyObject* names;                         ///< tuple: each variable's name, interned
  PyObject* values_template;               ///< {name: None} in declaration order
  PyObject* weakrefs;
};

PyTypeObject* states_type = nullptr;

// The keys of a state's dict, interned, and for each kind of strategy a template dict with those
// keys in their order (a state's dict is a copy whose values are then replaced: PyDict_Copy clones
// the key table). Made once, when the module is imported, and kept for the life of the interpreter.
PyObject* k_id = nullptr;
PyObject* k_initial = nullptr;
PyObject* k_values = nullptr;
PyObject* k_goal = nullptr;
PyObject* k_env_goal = nullptr;
PyObject* k_rank = nullptr;
PyObject* k_stuck = nullptr;
PyObject* k_successors = nullptr;
PyObject* system_template = nullptr;  ///< id, initial, values, goal, successors
PyObject* env_template = nullptr;     ///< id, initial, values, goal, env_goal, rank, system_stuck,
                                      ///< successors

StatesObject* S(PyObject* self) { return reinterpret_cast<StatesObject*>(self); }

const synth::Strategy& Strat(PyObject* self) { return *S(self)->data->strategy; }

/** d[key] = value, stealing @p value (nullptr: a failed constructor, its error set); false with
 * the Python error set on failure. */
bool SetStolen(PyObject* d, PyObject* key, PyObject* value) {
  if (value == nullptr) return false;
  const int rc = PyDict_SetItem(d, key, value);
  Py_DECREF(value);
  return rc == 0;
}

/** A list of the ints @p v, or nullptr with the error set. */
PyObject* IntList(const std::vector<int>& v) {
  PyObject* l = PyList_New(static_cast<Py_ssize_t>(v.size()));
  if (l == nullptr) return nullptr;
  for (std::size_t j = 0; j < v.size(); ++j) {
    PyObject* n = PyLong_FromLong(v[j]);
    if (n == nullptr) {
      Py_DECREF(l);
      return nullptr;
    }
    PyList_SET_ITEM(l, static_cast<Py_ssize_t>(j), n);
  }
  return l;
}

/** {name: value} of state @p i: bool for Booleans, int for integers. */
PyObject* ValuesDict(PyObject* self, std::size_t i) {
  const StatesObject* o = S(self);
  const synth::Specification& spec = *o->data->spec;
  const std::vector<synth::Variable>& vars = spec.variables();
  PyObject* values = PyDict_Copy(o->values_template);
  if (values == nullptr) return nullptr;
  for (std::size_t v = 0; v < vars.size(); ++v) {
    const std::int64_t x = Strat(self).Value(spec, static_cast<int>(i), static_cast<int>(v));
    if (!SetStolen(values, PyTuple_GET_ITEM(o->names, static_cast<Py_ssize_t>(v)),
                   vars[v].kind == synth::Variable::Kind::kBoolean ? PyBool_FromLong(x != 0)
                                                                   : PyLong_FromLongLong(x))) {
      Py_DECREF(values);
      return nullptr;
    }
  }
  return values;
}

/** State @p i (0 <= i < length) as {'id', 'initial', 'values', 'goal', ['env_goal', 'rank',
 * 'system_stuck',] 'successors'}, or nullptr with the error set. */
PyObject* StateDict(PyObject* self, std::size_t i) {
  const synth::Strategy& s = Strat(self);
  const synth::StrategyState& st = s.states[i];
  const bool env = s.kind == synth::Strategy::Kind::kEnvironment;
  PyObject* d = PyDict_Copy(env ? env_template : system_template);
  if (d == nullptr) return nullptr;
  bool ok = SetStolen(d, k_values, ValuesDict(self, i)) &&
            SetStolen(d, k_id, PyLong_FromSize_t(i)) &&
            SetStolen(d, k_initial, PyBool_FromLong(st.initial)) &&
            SetStolen(d, k_goal, PyLong_FromLong(st.goal)) &&
            SetStolen(d, k_successors, IntList(st.successors));
  if (ok && env)
    ok = SetStolen(d, k_env_goal, PyLong_FromLong(st.env_goal)) &&
         SetStolen(d, k_rank, PyLong_FromLong(st.rank)) &&
         SetStolen(d, k_stuck, PyBool_FromLong(st.system_stuck));
  if (!ok) {
    Py_DECREF(d);
    return nullptr;
  }
  return d;
}

PyObject* NoNew(PyTypeObject* type, PyObject*, PyObject*) {
  PyErr_Format(PyExc_TypeError, "cannot create '%s' instances: synth() makes them", type->tp_name);
  return nullptr;
}

void StatesDealloc(PyObject* self) {
  PyTypeObject* type = Py_TYPE(self);
  StatesObject* o = S(self);
  if (o->weakrefs != nullptr) PyObject_ClearWeakRefs(self);
  Py_XDECREF(o->names);
  Py_XDECREF(o->values_template);
  delete o->data;
  type->tp_free(self);
  Py_DECREF(type);  // a heap type: its instances hold a reference to it
}

Py_ssize_t StatesLength(PyObject* self) {
  return static_cast<Py_ssize_t>(Strat(self).states.size());
}

/** sq_item: also what iteration calls (i from 0 until IndexError); negative i already adjusted. */
PyObject* StatesItem(PyObject* self, Py_ssize_t i) {
  if (i < 0 || i >= StatesLength(self)) {
    PyErr_SetString(PyExc_IndexError, "strategy state index out of range");
    return nullptr;
  }
  return StateDict(self, static_cast<std::size_t>(i));
}

/** [i] and [a:b:c] (a list of dicts). */
PyObject* StatesSubscript(PyObject* self, PyObject* key) {
  return SequenceSubscript(self, key, StatesLength(self), StatesItem, "strategy state");
}

PyObject* StatesRepr(PyObject* self) {
  return PyUnicode_FromFormat("<rampart.StrategyStates: %zd states>", StatesLength(self));
}

/** == and != with a list (of dicts) or another StrategyStates: as list(self) would compare. */
PyObject* StatesCompare(PyObject* a, PyObject* b, int op) {
  if ((op != Py_EQ && op != Py_NE) || !(PyList_Check(b) || Py_TYPE(b) == states_type))
    Py_RETURN_NOTIMPLEMENTED;
  PyObject* la = PySequence_List(a);
  if (la == nullptr) return nullptr;
  PyObject* lb = PyList_Check(b) ? Py_NewRef(b) : PySequence_List(b);
  if (lb == nullptr) {
    Py_DECREF(la);
    return nullptr;
  }
  PyObject* r = PyObject_RichCompare(la, lb, op);
  Py_DECREF(la);
  Py_DECREF(lb);
  return r;
}

/** pickle and copy: the states as a list of dicts. */
PyObject* StatesReduce(PyObject* self, PyObject*) {
  return Py_BuildValue("(O(N))", reinterpret_cast<PyObject*>(&PyList_Type), PySequence_List(self));
}

PyMethodDef states_methods[] = {
    {"__reduce__", StatesReduce, METH_NOARGS, "pickle and copy make a list of the states' dicts"},
    {nullptr, nullptr, 0, nullptr}};

PyMemberDef states_members[] = {
    {"__weaklistoffset__", T_PYSSIZET, offsetof(StatesObject, weakrefs), READONLY, nullptr},
    {nullptr, 0, 0, 0, nullptr}};

PyType_Slot states_slots[] = {
    {Py_tp_doc,
     const_cast<char*>(
         "A strategy's states (synth()'s result['strategy']['states']): a read-only sequence "
         "(len, [i], slices, iteration; == with a list) whose items are dicts {'id', 'initial', "
         "'values', 'goal', 'successors'} (+ 'env_goal', 'rank', 'system_stuck' for a "
         "counter-strategy), each made as it is read; list(states) gives them all")},
    {Py_tp_dealloc, reinterpret_cast<void*>(StatesDealloc)},
    {Py_tp_new, reinterpret_cast<void*>(NoNew)},
    {Py_sq_length, reinterpret_cast<void*>(StatesLength)},
    {Py_sq_item, reinterpret_cast<void*>(StatesItem)},
    {Py_mp_length, reinterpret_cast<void*>(StatesLength)},
    {Py_mp_subscript, reinterpret_cast<void*>(StatesSubscript)},
    {Py_tp_repr, reinterpret_cast<void*>(StatesRepr)},
    {Py_tp_richcompare, reinterpret_cast<void*>(StatesCompare)},
    {Py_tp_methods, states_methods},
    {Py_tp_members, states_members},
    {0, nullptr}};

PyType_Spec states_spec = {"rampart._rampart.StrategyStates", sizeof(StatesObject), 0,
                           Py_TPFLAGS_DEFAULT, states_slots};

/** A new reference, or py::error_already_set if the C API failed (it set the Python error). */
py::object Checked(PyObject* o) {
  if (o == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(o);
}

/** A dict {key: None} for each of @p keys, in their order. */
PyObject* Template(std::initializer_list<PyObject*> keys) {
  py::object d = Checked(PyDict_New());
  for (PyObject* k : keys)
    if (PyDict_SetItem(d.ptr(), k, Py_None) != 0) throw py::error_already_set();
  return d.release().ptr();
}

}  // namespace

py::object MakeStrategyStates(std::shared_ptr<const synth::Specification> spec,
                              std::shared_ptr<const synth::Strategy> strategy) {
  const std::vector<synth::Variable>& vars = spec->variables();
  py::object names = Checked(PyTuple_New(static_cast<Py_ssize_t>(vars.size())));
  py::object values_template = Checked(PyDict_New());
  for (std::size_t v = 0; v < vars.size(); ++v) {
    PyObject* name = PyUnicode_FromStringAndSize(vars[v].name.data(),
                                                 static_cast<Py_ssize_t>(vars[v].name.size()));
    if (name == nullptr) throw py::error_already_set();
    PyUnicode_InternInPlace(&name);
    PyTuple_SET_ITEM(names.ptr(), static_cast<Py_ssize_t>(v), name);
    if (PyDict_SetItem(values_template.ptr(), name, Py_None) != 0) throw py::error_already_set();
  }
  auto data = std::make_unique<StrategyData>(StrategyData{std::move(spec), std::move(strategy)});
  auto* o = PyObject_New(StatesObject, states_type);
  if (o == nullptr) throw py::error_already_set();
  o->data = data.release();
  o->names = names.release().ptr();
  o->values_template = values_template.release().ptr();
  o->weakrefs = nullptr;
  return py::reinterpret_steal<py::object>(reinterpret_cast<PyObject*>(o));
}

void AddStrategyTypes(py::module_& m) {
  for (auto [key, text] : {std::pair{&k_id, "id"},
                           {&k_initial, "initial"},
                           {&k_values, "values"},
                           {&k_goal, "goal"},
                           {&k_env_goal, "env_goal"},
                           {&k_rank, "rank"},
                           {&k_stuck, "system_stuck"},
                           {&k_successors, "successors"}}) {
    *key = PyUnicode_InternFromString(text);
    if (*key == nullptr) throw py::error_already_set();
  }
  system_template = Template({k_id, k_initial, k_values, k_goal, k_successors});
  env_template =
      Template({k_id, k_initial, k_values, k_goal, k_env_goal, k_rank, k_stuck, k_successors});
  states_type = reinterpret_cast<PyTypeObject*>(PyType_FromSpec(&states_spec));
  if (states_type == nullptr) throw py::error_already_set();
  // the module holds a reference, and the pointer above one of its own (kept for the life of the
  // interpreter, as pybind11 keeps its types)
  m.attr("StrategyStates") =
      py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject*>(states_type));
}

}  // namespace rampart::python
