// What every bound value struct has: pickling from the list of its fields, and read-write
// properties that keep a configuration valid.
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

namespace unicycle_py {

namespace py = pybind11;

// --- Pickling ----------------------------------------------------------------------------------

template <class T, class = void>
struct HasValidate : std::false_type {};
template <class T>
struct HasValidate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};

/// Pickling of a value struct from the list of its fields: the state is the tuple of the fields,
/// and a restored object is validated (when its type has validate()) before it is returned, so
/// that a state edited by hand cannot make an object the constructors would refuse. A state of
/// at least `Oldest` fields (the struct as an older version pickled it, its fields being a
/// prefix of today's) loads with the fields it lacks at their defaults.
template <std::size_t Oldest, class T, class... V>
auto fieldPickleSince(V T::*... fields) {
  static_assert(Oldest >= 1 && Oldest <= sizeof...(V));
  return py::pickle(
      [fields...](const T& self) { return py::make_tuple(self.*fields...); },
      [fields...](const py::tuple& state) {
        if (state.size() < Oldest || state.size() > sizeof...(V))
          throw py::value_error("pickled state must have " +
                                (Oldest == sizeof...(V) ? std::string() : std::to_string(Oldest) + " to ") +
                                std::to_string(sizeof...(V)) + " fields, got " + std::to_string(state.size()));
        T out{};
        std::size_t i = 0;
        ((i < state.size() ? static_cast<void>(out.*fields = state[i].template cast<V>()) : static_cast<void>(0), ++i),
         ...);
        if constexpr (HasValidate<T>::value) out.validate();
        return out;
      });
}

/// fieldPickleSince with every field required.
template <class T, class... V>
auto fieldPickle(V T::*... fields) {
  return fieldPickleSince<sizeof...(V)>(fields...);
}

// --- Configurations: read-write from Python, valid at all times -----------------------------

/// The setter of a configuration field that keeps the struct valid: the value is set on a copy,
/// the copy is validated (T::validate names the field and the bound) and only then kept, so a
/// rejected value changes nothing.
template <class T, class V>
auto validatedSetter(V T::*member) {
  return [member](T& self, const V& value) {
    T copy = self;
    copy.*member = value;
    copy.validate();
    self = std::move(copy);
  };
}

/// The same for a field converted from Python by `assign(T&, value)` (arrays, optional limits).
template <class T, class Assign>
auto validatedSetterWith(Assign assign) {
  return [assign](T& self, const py::handle& value) {
    T copy = self;
    assign(copy, value);
    copy.validate();
    self = std::move(copy);
  };
}

/// A field read in place, so that `config.limits.max_speed = 0.25` changes `config` itself.
template <class T, class V>
py::cpp_function fieldGetter(V T::*member) {
  return py::cpp_function([member](T& self) -> V& { return self.*member; },
                          py::return_value_policy::reference_internal);
}

}  // namespace unicycle_py
