// Bindings of include/turboflutter/rotor/*.hpp into turboflutter._core.rotor (radians, as in C++).
// turboflutter/rotor.py is the public API (numpy in/out, input forms, degrees for IBPAs).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <turboflutter/rotor.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace {
namespace tr = turboflutter::rotor;
using RefXd = Eigen::Ref<const Eigen::MatrixXd>;
using RefXcd = Eigen::Ref<const Eigen::MatrixXcd>;
using RefVd = Eigen::Ref<const Eigen::VectorXd>;
using RefVcd = Eigen::Ref<const Eigen::VectorXcd>;
using release = py::call_guard<py::gil_scoped_release>;
}  // namespace

void bind_rotor(py::module_& m) {
    m.doc() = "Rotor formulations, frozen-frequency eigenvalues and mistuning (radians); see turboflutter.rotor.";

    // fourier.hpp
    m.def("ibpa_values", &tr::ibpa_values, py::arg("n_blades"), "sigma_n = 2 pi n / N [rad], n = 0..N-1.");
    m.def("fourier_matrix", &tr::fourier_matrix, py::arg("n_blades"), py::arg("dofs") = 1);
    m.def("standing_wave_matrix", &tr::standing_wave_matrix, py::arg("n_blades"), py::arg("dofs") = 1);
    m.def("standing_wave_scale", &tr::standing_wave_scale, py::arg("n_blades"), py::arg("dofs") = 1,
          "Diagonal of D = P^T P.");
    m.def(
        "standing_wave_columns",
        [](int n_blades) {
            std::vector<std::pair<int, bool>> out;
            for (const auto& c : tr::standing_wave_columns(n_blades)) out.emplace_back(c.harmonic, c.sine);
            return out;
        },
        py::arg("n_blades"), "Columns of P as (harmonic r, is_sine) pairs.");
    m.def("permutation_matrix", &tr::permutation_matrix, py::arg("n_blades"), py::arg("n_stations"),
          py::arg("dofs_per_station") = 1);

    // coordinates.hpp
    m.def("blade_from_travelling", &tr::blade_from_travelling, py::arg("q"), py::arg("n_blades"));
    m.def("travelling_from_blade", &tr::travelling_from_blade, py::arg("q"), py::arg("n_blades"));
    m.def("blade_from_standing", &tr::blade_from_standing, py::arg("q"), py::arg("n_blades"));
    m.def("standing_from_blade", &tr::standing_from_blade, py::arg("q"), py::arg("n_blades"));
    m.def("travelling_from_standing", &tr::travelling_from_standing, py::arg("q"), py::arg("n_blades"));
    m.def("standing_from_travelling", &tr::standing_from_travelling, py::arg("q"), py::arg("n_blades"));

    // influence.hpp
    m.def("influence_blocks", &tr::influence_blocks, py::arg("l"), release());
    m.def("influence_coefficients", &tr::influence_coefficients, py::arg("l"), release());
    m.def("circulant_from_blocks", &tr::circulant_from_blocks, py::arg("blocks"), release());
    m.def("travelling_wave_coefficients", &tr::travelling_wave_coefficients, py::arg("L"), py::arg("n_blades"),
          release());
    m.def("circulant_deviation", &tr::circulant_deviation, py::arg("L"), py::arg("n_blades"), release());

    // eigenvalues.hpp
    py::class_<tr::FrozenResult>(m, "FrozenResult")
        .def_readonly("s", &tr::FrozenResult::s)
        .def_readonly("blade_vectors", &tr::FrozenResult::blade_vectors)
        .def_readonly("travelling_vectors", &tr::FrozenResult::travelling_vectors)
        .def_readonly("standing_vectors", &tr::FrozenResult::standing_vectors)
        .def_readonly("n_blades", &tr::FrozenResult::n_blades)
        .def_readonly("dofs", &tr::FrozenResult::dofs)
        .def_readonly("converged", &tr::FrozenResult::converged)
        .def_readonly("message", &tr::FrozenResult::message);
    m.def(
        "frozen_eigenvalues",
        [](const RefXd& mass, const RefXd& stiffness, const RefXcd& aero, const RefXd& damping, int n_blades,
           bool compute_vectors) {
            tr::FrozenOptions opt;
            opt.n_blades = n_blades;
            opt.compute_vectors = compute_vectors;
            return tr::frozen_eigenvalues(mass, stiffness, aero, damping, opt);
        },
        py::arg("mass"), py::arg("stiffness"), py::arg("aero_stiffness"), py::arg("damping"), py::arg("n_blades") = 0,
        py::arg("compute_vectors") = false, release(),
        "Full N*G x N*G matrices; damping a 0 x 0 array for none.");

    m.def("eigensolver_backend", &tr::eigensolver_backend,
          "Dense complex eigensolver of the build: 'lapack-zgeev' or 'eigen'.");
    py::class_<tr::WaveRoots>(m, "WaveRoots")
        .def_readonly("s", &tr::WaveRoots::s)
        .def_readonly("wave", &tr::WaveRoots::wave)
        .def_readonly("converged", &tr::WaveRoots::converged)
        .def_readonly("message", &tr::WaveRoots::message);
    m.def("travelling_wave_eigenvalues", &tr::travelling_wave_eigenvalues, py::arg("mass_blade"),
          py::arg("stiffness_blade"), py::arg("aero_coefficients"), py::arg("damping_blade"), release());
    m.def("standing_wave_eigenvalues", &tr::standing_wave_eigenvalues, py::arg("mass_blade"),
          py::arg("stiffness_blade"), py::arg("aero_coefficients"), py::arg("damping_blade"), release());

    // mistuning.hpp
    py::enum_<tr::MistuningKind>(m, "MistuningKind")
        .value("mass", tr::MistuningKind::Mass)
        .value("stiffness", tr::MistuningKind::Stiffness);
    py::enum_<tr::Distribution>(m, "Distribution")
        .value("normal", tr::Distribution::Normal)
        .value("uniform", tr::Distribution::Uniform);
    m.def("parse_mistuning_kind", &tr::parse_mistuning_kind, py::arg("name"));
    m.def("parse_distribution", &tr::parse_distribution, py::arg("name"));
    m.def("alternate_mistuning", &tr::alternate_mistuning, py::arg("n_blades"), py::arg("amplitude"),
          py::arg("zero_mean") = false);
    m.def("random_mistuning", &tr::random_mistuning, py::arg("n_blades"), py::arg("std_dev"), py::arg("seed"),
          py::arg("distribution") = tr::Distribution::Normal);
    m.def("mistune", &tr::mistune, py::arg("blade"), py::arg("eps"));
    m.def("eigenvalue_centroid", &tr::eigenvalue_centroid, py::arg("s"), py::arg("n_blades"));

    py::class_<tr::CentroidPrediction>(m, "CentroidPrediction")
        .def_readonly("tuned_frequency", &tr::CentroidPrediction::tuned_frequency)
        .def_readonly("self_term", &tr::CentroidPrediction::self_term)
        .def_readonly("shift", &tr::CentroidPrediction::shift)
        .def_readonly("centroid", &tr::CentroidPrediction::centroid);
    m.def("predict_centroid", &tr::predict_centroid, py::arg("mass_blade"), py::arg("stiffness_blade"),
          py::arg("aero_self"), py::arg("mean_mistuning"), py::arg("kind") = tr::MistuningKind::Mass);

    py::class_<tr::MonteCarloParams>(m, "MonteCarloParams")
        .def(py::init<>())
        .def_readwrite("mass_blade", &tr::MonteCarloParams::mass_blade)
        .def_readwrite("stiffness_blade", &tr::MonteCarloParams::stiffness_blade)
        .def_readwrite("damping_blade", &tr::MonteCarloParams::damping_blade)
        .def_readwrite("aero_stiffness", &tr::MonteCarloParams::aero_stiffness)
        .def_readwrite("n_blades", &tr::MonteCarloParams::n_blades)
        .def_readwrite("std_dev", &tr::MonteCarloParams::std_dev)
        .def_readwrite("distribution", &tr::MonteCarloParams::distribution)
        .def_readwrite("kind", &tr::MonteCarloParams::kind)
        .def_readwrite("n_samples", &tr::MonteCarloParams::n_samples)
        .def_readwrite("seed", &tr::MonteCarloParams::seed)
        .def_readwrite("threads", &tr::MonteCarloParams::threads)
        .def("validate", &tr::MonteCarloParams::validate);
    py::class_<tr::MonteCarloResult>(m, "MonteCarloResult")
        .def_readonly("max_real", &tr::MonteCarloResult::max_real)
        .def_readonly("least_stable", &tr::MonteCarloResult::least_stable)
        .def_readonly("mistuning", &tr::MonteCarloResult::mistuning)
        .def_readonly("tuned_least_stable", &tr::MonteCarloResult::tuned_least_stable)
        .def_readonly("mean_max_real", &tr::MonteCarloResult::mean_max_real)
        .def_readonly("std_max_real", &tr::MonteCarloResult::std_max_real)
        .def_readonly("unstable_fraction", &tr::MonteCarloResult::unstable_fraction)
        .def_readonly("threads_used", &tr::MonteCarloResult::threads_used)
        .def_readonly("converged", &tr::MonteCarloResult::converged)
        .def_readonly("message", &tr::MonteCarloResult::message);
    m.def("monte_carlo", &tr::monte_carlo, py::arg("params"), release());
    m.def("sample_seed", &tr::sample_seed, py::arg("seed"), py::arg("sample"));
}
