// unicycle._core: The rotation group SO(2) (so2.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindSo2(py::module_& m) {
  py::class_<SO2d>(m, "SO2", "A planar rotation, stored as (cos θ, sin θ). R e1 is the forward direction.")
      .def(py::init([](double angle) {
             detail::requireFinite("angle", angle);
             return SO2d(angle);
           }),
           py::arg("angle") = 0.0, "exp(hat(angle)).")
      .def_static("from_cos_sin", &SO2d::fromCosSin, py::arg("cos"), py::arg("sin"),
                  "From (cos θ, sin θ), scaled onto the unit circle.")
      .def_static(
          "from_matrix",
          [](const py::handle& matrix, double tolerance) {
            return SO2d::fromMatrix(mat2(matrix, "matrix"), tolerance);
          },
          py::arg("matrix"), py::arg("tolerance") = defaultTolerance<double>(),
          "From a rotation matrix: max|MᵀM − I| ≤ tolerance and det > 0, else ValueError.")
      .def_static(
          "exp",
          [](double w) {
            detail::requireFinite("angle", w);
            return SO2d::exp(w);
          },
          py::arg("angle"))
      .def_static("hat", &SO2d::hat, py::arg("w"), "hat(w) = [[0, -w], [w, 0]].")
      .def_static(
          "vee", [](const py::handle& m) { return SO2d::vee(mat2(m, "matrix")); }, py::arg("matrix"),
          "vee(M) = (M10 − M01)/2.")
      .def("log", &SO2d::log, "The angle, in (−π, π].")
      .def("angle", &SO2d::angle, "The angle, in (−π, π].")
      .def("matrix", &SO2d::matrix)
      .def("inverse", &SO2d::inverse)
      .def_property_readonly("cos", &SO2d::cos)
      .def_property_readonly("sin", &SO2d::sin)
      .def(
          "forward", [](const SO2d& r) { return toArray(r.forward()); }, "R e1.")
      .def(
          "left", [](const SO2d& r) { return toArray(r.left()); }, "R e2.")
      .def(
          "act", [](const SO2d& r, const py::handle& x) { return toArray(r * vec2(x, "vector")); }, py::arg("vector"))
      .def("plus", &SO2d::plus, py::arg("angle"), "R exp(hat(angle)).")
      .def("minus", &SO2d::minus, py::arg("other"), "log(other⁻¹ R), in (−π, π].")
      .def(
          "normalize", [](SO2d r) { return r.normalize(); }, "A copy rescaled to unit norm.")
      .def("norm_error", &SO2d::normError)
      .def("is_approx", &SO2d::isApprox, py::arg("other"), py::arg("tolerance") = defaultTolerance<double>())
      .def(
          "__mul__", [](const SO2d& a, const SO2d& b) { return a * b; }, py::is_operator())
      .def(
          "__mul__", [](const SO2d& a, const py::array& x) { return toArray(a * vec2(x, "vector")); },
          py::is_operator())
      .def("__repr__", [](const SO2d& r) { return "SO2(angle=" + fmt(r.angle()) + ")"; })
      .def(py::pickle([](const SO2d& r) { return py::make_tuple(r.cos(), r.sin()); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "SO2", {2});
                        // kept bit for bit (fromCosSin would rescale it), but only a rotation is kept
                        const SO2d r = SO2d::fromCosSinUnchecked(t[0].cast<double>(), t[1].cast<double>());
                        if (!(std::abs(r.normError()) <= defaultTolerance<double>()))
                          throw py::value_error("pickled SO2 state must be (cos θ, sin θ) of norm 1, got (" +
                                                fmt(r.cos()) + ", " + fmt(r.sin()) + ")");
                        return r;
                      }));
}

}  // namespace unicycle_py
