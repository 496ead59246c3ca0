// Bindings of include/turboflutter/statespace.hpp into turboflutter._core.statespace.
// Radians here (as in C++); turboflutter/statespace.py is the degree-based public API.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <turboflutter/core/error.hpp>
#include <turboflutter/flutter.hpp>
#include <turboflutter/statespace.hpp>

#include "aero_arg.hpp"

#include <string>
#include <vector>

namespace py = pybind11;

namespace {
namespace ts = turboflutter::statespace;
namespace tf = turboflutter::flutter;

ts::RogerOptions roger_options(int n_lags, const std::vector<double>& lags, bool fit_lags, double zero_weight,
                               double tol, int max_iter) {
    ts::RogerOptions o;
    o.n_lags = n_lags;
    o.lags = lags;
    o.fit_lags = fit_lags;
    o.zero_weight = zero_weight;
    o.tol = tol;
    o.max_iter = max_iter;
    return o;
}
}  // namespace

void bind_statespace(py::module_& m) {
    m.doc() = "State-space aeroelastic models: Roger fits, eq. 7.3-7.8 assembly, eigenvalues, free response";

    py::class_<ts::RogerFit>(m, "RogerFit",
                             "Roger approximation of a strip transfer matrix: H(lambda) ~ D0 + D1 (i lambda) + D2 (i lambda)^2 + sum_j A_j / (p_j + i lambda)")
        .def_readonly("D0", &ts::RogerFit::D0)
        .def_readonly("D1", &ts::RogerFit::D1)
        .def_readonly("D2", &ts::RogerFit::D2)
        .def_readonly("A", &ts::RogerFit::A)
        .def_readonly("lags", &ts::RogerFit::lags)
        .def_readonly("residual", &ts::RogerFit::residual)
        .def_readonly("max_error", &ts::RogerFit::max_error)
        .def_readonly("iterations", &ts::RogerFit::iterations)
        .def_readonly("converged", &ts::RogerFit::converged)
        .def_readonly("message", &ts::RogerFit::message)
        .def_property_readonly("size", &ts::RogerFit::size)
        .def("evaluate", &ts::RogerFit::evaluate, py::arg("reduced_frequency"), "The approximation at lambda.")
        .def("__repr__", [](const ts::RogerFit& f) {
            return "RogerFit(size=" + std::to_string(f.size()) + ", n_lags=" + std::to_string(f.lags.size()) +
                   ", residual=" + turboflutter::detail::to_string_prec(f.residual) + ")";
        });

    m.def(
        "roger_fit",
        [](const Eigen::VectorXd& lam, const std::vector<Eigen::MatrixXcd>& samples, int n_lags,
           const std::vector<double>& lags, bool fit_lags, double zero_weight, double tol, int max_iter) {
            return ts::roger_fit(lam, samples, roger_options(n_lags, lags, fit_lags, zero_weight, tol, max_iter));
        },
        py::arg("reduced_frequency"), py::arg("samples"), py::arg("n_lags") = 2, py::arg("lags") = std::vector<double>{},
        py::arg("fit_lags") = true, py::arg("zero_weight") = 10.0, py::arg("tol") = 1e-10, py::arg("max_iter") = 200,
        "Roger fit of samples H(lambda_k) (a list of nh x nh complex matrices).");

    m.def("strip_transfer", &ts::strip_transfer, py::arg("linsub_block"), py::arg("reduced_frequency"),
          "H(lambda) = [[i lambda C00, C01], [i lambda C10, C11]] from a LINSUB 2 x 2 block.");

    m.def(
        "fit_strips",
        [](const tf::BladeModel& model, double ibpa, const Eigen::VectorXd& lam, int n_lags,
           const std::vector<double>& lags, bool fit_lags, double zero_weight, double tol, int max_iter,
           const py::object& aero, int n_points, const std::string& kernel) {
            const tf::AeroProvider a = turboflutter_py::make_aero(aero, n_points, kernel);
            const ts::RogerOptions o = roger_options(n_lags, lags, fit_lags, zero_weight, tol, max_iter);
            py::gil_scoped_release release;
            return ts::fit_strips(model, ibpa, lam, o, a);
        },
        py::arg("model"), py::arg("ibpa"), py::arg("reduced_frequency"), py::arg("n_lags") = 2,
        py::arg("lags") = std::vector<double>{}, py::arg("fit_lags") = true, py::arg("zero_weight") = 10.0,
        py::arg("tol") = 1e-10, py::arg("max_iter") = 200, py::arg("aero") = py::none(), py::arg("n_points") = 0,
        py::arg("kernel") = "auto", "Roger fits of every strip's H_m at IBPA sigma [rad].");

    py::class_<ts::StateSpaceModel>(m, "StateSpaceModel", "State-space aeroelastic model (eq. 7.8), z' = A z.")
        .def_readonly("A", &ts::StateSpaceModel::A)
        .def_readonly("M_ae", &ts::StateSpaceModel::M_ae)
        .def_readonly("C_ae", &ts::StateSpaceModel::C_ae)
        .def_readonly("K_ae", &ts::StateSpaceModel::K_ae)
        .def_readonly("n_modes", &ts::StateSpaceModel::n_modes)
        .def_readonly("n_aero_states", &ts::StateSpaceModel::n_aero_states)
        .def_readonly("structural_eigenvalues", &ts::StateSpaceModel::structural_eigenvalues)
        .def_property_readonly("n_states", &ts::StateSpaceModel::n_states);

    m.def("state_space", &ts::state_space, py::arg("model"), py::arg("fits"),
          "Assemble the state-space model from a BladeModel and one Roger fit per strip.");
    py::class_<ts::StateSpaceRoots>(m, "StateSpaceRoots", R"doc(Eigenvalues of a state-space model (read-only).

Attributes
----------
eigenvalues : ndarray of complex
    All eigenvalues of the state matrix [1/s].
aeroelastic : ndarray of complex, shape (P,)
    The oscillatory roots (Im > 0) assigned to the structural modes, by increasing frequency.
damping_ratio, frequency_hz : ndarray, shape (P,)
modal_vectors : ndarray of complex, shape (P, P)
complete : bool
    All P aeroelastic roots found.
message : str
)doc")
        .def_readonly("eigenvalues", &ts::StateSpaceRoots::eigenvalues)
        .def_readonly("aeroelastic", &ts::StateSpaceRoots::aeroelastic)
        .def_readonly("damping_ratio", &ts::StateSpaceRoots::damping_ratio)
        .def_readonly("frequency_hz", &ts::StateSpaceRoots::frequency_hz)
        .def_readonly("modal_vectors", &ts::StateSpaceRoots::modal_vectors)
        .def_readonly("complete", &ts::StateSpaceRoots::complete)
        .def_readonly("message", &ts::StateSpaceRoots::message)
        .def("__repr__", [](const ts::StateSpaceRoots& r) {
            return py::str("StateSpaceRoots(n_eigenvalues={}, P={}, complete={})")
                .format(r.eigenvalues.size(), r.aeroelastic.size(), r.complete);
        });
    m.def("state_space_roots", &ts::state_space_roots, py::arg("model"),
          "Eigenvalues of a state-space model (a StateSpaceRoots).");
    m.def("free_response", &ts::free_response, py::arg("model"), py::arg("z0"), py::arg("times"),
          "Modal coordinates q(t) (P x n_times) from the initial state z0.");
}
