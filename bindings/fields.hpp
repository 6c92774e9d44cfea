// What every bound value struct has: pickling from the list of its fields, and read-write
// properties that keep a configuration valid.
#pragma once

#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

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
          throw py::value_error("pickled " + py::type::of<T>().attr("__name__").template cast<std::string>() +
                                " state must have " +
                                (Oldest == sizeof...(V) ? std::string() : std::to_string(Oldest) + " to ") +
                                std::to_string(sizeof...(V)) + " fields, got " + std::to_string(state.size()));
        T out{};
        std::size_t i = 0;
        ((i < state.size() ? static_cast<void>(out.*fields = state[i].template cast<V>()) : static_cast<void>(0), ++i),
         ...);
        if constexpr (HasValidate<T>::value) unicycle::detail::require(out.validate());
        return out;
      });
}

/// fieldPickleSince with every field required.
template <class T, class... V>
auto fieldPickle(V T::*... fields) {
  return fieldPickleSince<sizeof...(V)>(fields...);
}

/// A pickled state read by hand: the tuple, checked to have one of the lengths the versions of
/// `what` wrote (oldest first, each a prefix of the next: a group of fields added at once is
/// either there whole or not at all). Any other length is refused with a ValueError naming
/// `what` and the lengths, so that a state cut short or run long is never half read.
class PickledState {
 public:
  PickledState(const py::tuple& state, std::string what, std::initializer_list<std::size_t> sizes)
      : tuple_(state), what_(std::move(what)), sizes_(sizes) {
    if (std::find(sizes_.begin(), sizes_.end(), tuple_.size()) != sizes_.end()) return;
    std::string lengths;
    for (std::size_t i = 0; i < sizes_.size(); ++i)
      lengths += (i == 0 ? "" : i + 1 == sizes_.size() ? " or " : ", ") + std::to_string(sizes_[i]);
    throw py::value_error("pickled " + what_ + " state must have " + lengths + " fields, got " +
                          std::to_string(tuple_.size()));
  }

  /// True when the state holds the fields of the version that wrote `size` of them (one of the
  /// lengths given: asking for another is a mistake of the loader, not of the state).
  bool has(std::size_t size) const {
    if (std::find(sizes_.begin(), sizes_.end(), size) == sizes_.end())
      throw std::logic_error("no version of the pickled " + what_ + " state has " + std::to_string(size) + " fields");
    return tuple_.size() >= size;
  }
  std::size_t size() const noexcept { return tuple_.size(); }
  py::object operator[](std::size_t i) const { return tuple_[i]; }

 private:
  py::tuple tuple_;
  std::string what_;
  std::vector<std::size_t> sizes_;
};

// --- Configurations: read-write from Python, valid at all times -----------------------------

/// The setter of a configuration field that keeps the struct valid: the value is set on a copy,
/// the copy is validated (T::validate names the field and the bound) and only then kept, so a
/// rejected value changes nothing.
template <class T, class V>
auto validatedSetter(V T::*member) {
  return [member](T& self, const V& value) {
    T copy = self;
    copy.*member = value;
    unicycle::detail::require(copy.validate());
    self = std::move(copy);
  };
}

/// The same for a field converted from Python by `assign(T&, value)` (arrays, optional limits).
template <class T, class Assign>
auto validatedSetterWith(Assign assign) {
  return [assign](T& self, const py::handle& value) {
    T copy = self;
    assign(copy, value);
    unicycle::detail::require(copy.validate());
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
