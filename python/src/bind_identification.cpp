// Bindings of include/turboflutter/identification.hpp into turboflutter._core.identification.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <turboflutter/identification.hpp>

namespace py = pybind11;

void bind_identification(py::module_& m) {
    namespace ti = turboflutter::identification;
    m.doc() = "Identification from sampled signals: harmonic fit, work per cycle, frequency response";

    py::class_<ti::HarmonicFit>(m, "HarmonicFit", "Amplitude and phase of a periodic signal, y ~ Re(Y exp(i w t)).")
        .def_readonly("amplitude", &ti::HarmonicFit::amplitude)
        .def_readonly("mean", &ti::HarmonicFit::mean)
        .def_readonly("harmonics", &ti::HarmonicFit::harmonics)
        .def_readonly("distortion", &ti::HarmonicFit::distortion)
        .def_readonly("residual", &ti::HarmonicFit::residual)
        .def_readonly("periods", &ti::HarmonicFit::periods)
        .def_readonly("samples", &ti::HarmonicFit::samples);
    m.def("harmonic_fit", &ti::harmonic_fit, py::arg("t"), py::arg("y"), py::arg("omega"), py::arg("periods") = 0,
          py::arg("n_harmonics") = 3, "Mean, fundamental and harmonics over the last whole periods.");
    m.def("frequency_response", &ti::frequency_response, py::arg("t"), py::arg("q"), py::arg("y"), py::arg("omega"),
          "H(w) = F{y'} / F{q'} from transient signals at rest at t[0] and settled at the end.");
    m.def("work_per_cycle", &ti::work_per_cycle, py::arg("t"), py::arg("q"), py::arg("y"), py::arg("omega"),
          py::arg("periods") = 0, "Work of the load y on the motion q per period.");
    m.def("step_motion", &ti::step_motion, py::arg("t"), py::arg("amplitude"), py::arg("t0"), py::arg("tau"),
          "Step with the cosine ramp of eq. 8.6.");
}
