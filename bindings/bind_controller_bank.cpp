// unicycle._core: many robots per call (controller_bank.hpp).
#include "bindings.hpp"

namespace unicycle_py {

namespace {

struct PyControllerBank {
  ControllerBankd bank;
  Referenced reference;
};

std::vector<Vec2> positionsOf(const PyControllerBank& b, const py::handle& positions) {
  return rows2(positions, "positions", static_cast<py::ssize_t>(b.bank.size()));
}

std::vector<double> headingsOf(const PyControllerBank& b, const py::handle& headings) {
  auto h = vec1(headings, "headings");
  if (h.size() != b.bank.size())
    throw py::value_error("headings must have shape (" + std::to_string(b.bank.size()) + ",), got (" +
                          std::to_string(h.size()) + ",)");
  return h;
}

}  // namespace

void bindControllerBank(py::module_& m) {
  py::class_<PyControllerBank>(m, "ControllerBank",
                               "N Controllers with one configuration on one reference, stepped from arrays in one "
                               "call without the GIL. Robot i is exactly the Controller it would be alone.")
      .def(py::init([](const ControllerConfigd& config, std::size_t robots, const py::handle& reference) {
             return PyControllerBank{ControllerBankd(config, robots), requireReference(reference)};
           }),
           py::arg("config"), py::arg("robots"), py::arg("reference"))
      .def("__len__", [](const PyControllerBank& b) { return b.bank.size(); })
      .def(
          "pause", [](PyControllerBank& b, std::size_t i) { b.bank.pause(i); }, py::arg("robot"),
          "Stop robot `robot`'s reference clock (Controller.pause).")
      .def(
          "resume", [](PyControllerBank& b, std::size_t i) { b.bank.resume(i); }, py::arg("robot"),
          "Start robot `robot`'s reference clock again (Controller.resume).")
      .def_property_readonly("config", [](const PyControllerBank& b) { return b.bank.config(); })
      .def(
          "reset",
          [](PyControllerBank& b, const py::handle& positions, const py::handle& headings) {
            const auto x = positionsOf(b, positions);
            const auto h = headingsOf(b, headings);
            for (double a : h) detail::requireFinite("headings", a);
            ControllerBankd next = b.bank;  // all or nothing
            for (std::size_t i = 0; i < x.size(); ++i) next.reset(i, x[i], SO2d(h[i]));
            b.bank = std::move(next);
          },
          py::arg("positions"), py::arg("headings"), "Start every robot from its measured pose, at rest.")
      .def(
          "step",
          [](PyControllerBank& b, double t, const py::handle& positions, const py::handle& headings) {
            const auto x = positionsOf(b, positions);
            const auto h = headingsOf(b, headings);
            const auto n = static_cast<py::ssize_t>(b.bank.size());
            std::vector<Commandd> commands(b.bank.size());
            std::vector<Status> statuses(b.bank.size());
            {
              py::gil_scoped_release release;
              b.bank.step(t, x.data(), h.data(), b.reference, commands.data(), statuses.data());
            }
            py::array_t<double> v(n), r(n);
            py::array_t<int> s(n);
            for (py::ssize_t i = 0; i < n; ++i) {
              v.mutable_at(i) = commands[i].speed;
              r.mutable_at(i) = commands[i].yaw_rate;
              s.mutable_at(i) = static_cast<int>(statuses[i]);
            }
            py::dict out;
            out["speed"] = v;
            out["yaw_rate"] = r;
            out["status"] = s;
            return out;
          },
          py::arg("t"), py::arg("positions"), py::arg("headings"),
          "One period for every robot: positions (n, 2) and headings (n,) in; a dict of arrays speed, yaw_rate and "
          "status (the Status values as integers) out.")
      .def(py::pickle(
          [](const PyControllerBank& b) {
            py::list controllers;  // each pickled as a Controller
            for (std::size_t i = 0; i < b.bank.size(); ++i) controllers.append(PyController{b.bank[i], std::nullopt});
            return py::make_tuple(b.bank.config(), fromReference(b.reference), controllers);
          },
          [](const py::tuple& state) {
            const PickledState t(state, "ControllerBank", {3});
            const auto controllers = t[2].cast<py::list>();
            PyControllerBank b{ControllerBankd(t[0].cast<ControllerConfigd>(), controllers.size()),
                               requireReference(t[1])};
            for (std::size_t i = 0; i < controllers.size(); ++i)
              b.bank[i].restore(controllers[i].cast<const PyController&>().controller.snapshot());
            return b;
          }))
      .def("__repr__", [](const PyControllerBank& b) {
        return "ControllerBank(robots=" + std::to_string(b.bank.size()) + ", period=" + fmt(b.bank.config().period) +
               ")";
      });
}

}  // namespace unicycle_py
