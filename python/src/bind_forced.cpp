// Bindings of include/turboflutter/forced.hpp into turboflutter._core.forced.
// Radians here (as in C++); turboflutter/forced.py is the degree-based public API.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <turboflutter/core/error.hpp>
#include <turboflutter/forced.hpp>

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

namespace tf = turboflutter::forced;
namespace fl = turboflutter::flutter;
using cd = std::complex<double>;

tf::Excitation excitation(std::vector<cd> vorticity, std::vector<cd> pressure_upstream, std::vector<cd> pressure_downstream) {
    tf::Excitation e;
    e.vorticity = std::move(vorticity);
    e.pressure_upstream = std::move(pressure_upstream);
    e.pressure_downstream = std::move(pressure_downstream);
    return e;
}

tf::ForcedOptions options(int coupling_neighbours, const std::string& solver, int threads, bool check_stability,
                          int n_points, const std::string& kernel, int aero_samples, double interpolation_tol) {
    tf::ForcedOptions o;
    o.coupling_neighbours = coupling_neighbours;
    o.solver = tf::parse_solver(solver);
    o.threads = threads;
    o.check_stability = check_stability;
    o.n_points = n_points;
    o.kernel = kernel;
    o.aero_samples = aero_samples;
    o.interpolation_tol = interpolation_tol;
    o.validate();
    return o;
}

tf::ForcedProblem problem(const fl::BladeModel& model, int n_blades, double ibpa, tf::Excitation ex,
                          std::vector<fl::StructuralModel> blades) {
    tf::ForcedProblem p;
    p.blade = model;
    p.n_blades = n_blades;
    p.ibpa = ibpa;
    p.excitation = std::move(ex);
    p.blades = std::move(blades);
    return p;
}

}  // namespace

void bind_forced(py::module_& m) {
    m.doc() = "Forced response of tuned and mistuned blade rows to wakes and pressure waves (radians).";

    py::class_<tf::ForcedResult>(m, "ForcedResult", "A forced-response sweep (see forced/response.hpp).")
        .def_readonly("frequency_hz", &tf::ForcedResult::frequency_hz)
        .def_readonly("n_blades", &tf::ForcedResult::n_blades)
        .def_readonly("n_modes", &tf::ForcedResult::n_modes)
        .def_readonly("n_strips", &tf::ForcedResult::n_strips)
        .def_readonly("ibpa", &tf::ForcedResult::ibpa)
        .def_readonly("mistuned", &tf::ForcedResult::mistuned)
        .def_readonly("modal_amplitude", &tf::ForcedResult::modal_amplitude)
        .def_readonly("force", &tf::ForcedResult::force)
        .def_readonly("peak_amplitude", &tf::ForcedResult::peak_amplitude)
        .def_readonly("peak_frequency_hz", &tf::ForcedResult::peak_frequency_hz)
        .def_readonly("peak_value", &tf::ForcedResult::peak_value)
        .def_readonly("solver_used", &tf::ForcedResult::solver_used)
        .def_readonly("coupling_neighbours", &tf::ForcedResult::coupling_neighbours)
        .def_readonly("coupling_dropped", &tf::ForcedResult::coupling_dropped)
        .def_readonly("residual", &tf::ForcedResult::residual)
        .def_readonly("aero_samples", &tf::ForcedResult::aero_samples)
        .def_readonly("aero_interpolation_error", &tf::ForcedResult::aero_interpolation_error)
        .def_readonly("cascade_solves", &tf::ForcedResult::cascade_solves)
        .def_readonly("tuned_eigenvalues", &tf::ForcedResult::tuned_eigenvalues)
        .def_readonly("tuned_damping_ratio", &tf::ForcedResult::tuned_damping_ratio)
        .def_readonly("message", &tf::ForcedResult::message);

    m.def(
        "response",
        [](const fl::BladeModel& model, const std::vector<double>& frequency_hz, int n_blades, double ibpa,
           std::vector<cd> vorticity, std::vector<cd> pressure_upstream, std::vector<cd> pressure_downstream,
           std::vector<fl::StructuralModel> blades, int coupling_neighbours, const std::string& solver, int threads,
           bool check_stability, int n_points, const std::string& kernel, int aero_samples, double interpolation_tol) {
            const tf::ForcedOptions o = options(coupling_neighbours, solver, threads, check_stability, n_points, kernel,
                                                aero_samples, interpolation_tol);
            const tf::ForcedProblem p =
                problem(model, n_blades, ibpa,
                        excitation(std::move(vorticity), std::move(pressure_upstream), std::move(pressure_downstream)),
                        std::move(blades));
            py::gil_scoped_release release;
            return tf::response(p, frequency_hz, o);
        },
        py::arg("model"), py::arg("frequency_hz"), py::arg("n_blades"), py::arg("ibpa"), py::arg("vorticity"),
        py::arg("pressure_upstream"), py::arg("pressure_downstream"), py::arg("blades"),
        py::arg("coupling_neighbours") = -1, py::arg("solver") = "auto", py::arg("threads") = 1,
        py::arg("check_stability") = true, py::arg("n_points") = 0, py::arg("kernel") = "auto",
        py::arg("aero_samples") = -1, py::arg("interpolation_tol") = 1e-9,
        "Forced response over frequency_hz (tuned when blades is empty); see forced/response.hpp.");

    m.def("engine_order_ibpa", &tf::engine_order_ibpa, py::arg("engine_order"), py::arg("n_blades"),
          py::arg("rotation"));
    m.def("rotation_direction", &tf::rotation_direction, py::arg("model"));
    m.def("sparse_available", &tf::sparse_available);
    m.def("whitehead_bound", &tf::whitehead_bound, py::arg("n_blades"));
    m.def("amplification_factor", &tf::amplification_factor, py::arg("mistuned"), py::arg("tuned"));
    m.def("amplification_factor_per_mode", &tf::amplification_factor_per_mode, py::arg("mistuned"), py::arg("tuned"));
    m.def("mistuned_blades", &tf::mistuned_blades, py::arg("tuned"), py::arg("n_blades"), py::arg("stiffness_eps"),
          py::arg("mass_eps") = std::vector<double>(), py::arg("damping_eps") = std::vector<double>());

    py::class_<tf::MonteCarloResult>(m, "MonteCarloResult", "Amplification factors over random mistuning.")
        .def_readonly("std_dev", &tf::MonteCarloResult::std_dev)
        .def_readonly("n_samples", &tf::MonteCarloResult::n_samples)
        .def_readonly("n_blades", &tf::MonteCarloResult::n_blades)
        .def_readonly("amplification", &tf::MonteCarloResult::amplification)
        .def_readonly("mistuning", &tf::MonteCarloResult::mistuning)
        .def_readonly("mean", &tf::MonteCarloResult::mean)
        .def_readonly("std", &tf::MonteCarloResult::std)
        .def_readonly("max", &tf::MonteCarloResult::max)
        .def_readonly("whitehead_bound", &tf::MonteCarloResult::whitehead_bound)
        .def_readonly("tuned", &tf::MonteCarloResult::tuned)
        .def_readonly("solver_used", &tf::MonteCarloResult::solver_used)
        .def_readonly("residual", &tf::MonteCarloResult::residual);

    m.def(
        "amplification_monte_carlo",
        [](const fl::BladeModel& model, const std::vector<double>& frequency_hz, int n_blades, double ibpa,
           std::vector<cd> vorticity, std::vector<cd> pressure_upstream, std::vector<cd> pressure_downstream,
           std::vector<double> std_dev, int n_samples, std::uint64_t seed, const std::string& distribution,
           int threads, int coupling_neighbours, const std::string& solver, bool check_stability, int n_points,
           const std::string& kernel, int aero_samples, double interpolation_tol) {
            tf::MonteCarloOptions mc;
            mc.forced = options(coupling_neighbours, solver, 1, check_stability, n_points, kernel, aero_samples,
                                interpolation_tol);
            mc.forced.threads = threads;
            mc.std_dev = std::move(std_dev);
            mc.n_samples = n_samples;
            mc.seed = seed;
            if (distribution == "normal")
                mc.distribution = turboflutter::rotor::Distribution::Normal;
            else if (distribution == "uniform")
                mc.distribution = turboflutter::rotor::Distribution::Uniform;
            else
                throw turboflutter::InvalidArgument("distribution must be 'normal' or 'uniform', got '" + distribution + "'");
            mc.threads = threads;
            mc.validate();
            const tf::ForcedProblem p =
                problem(model, n_blades, ibpa,
                        excitation(std::move(vorticity), std::move(pressure_upstream), std::move(pressure_downstream)),
                        {});
            py::gil_scoped_release release;
            return tf::amplification_monte_carlo(p, frequency_hz, mc);
        },
        py::arg("model"), py::arg("frequency_hz"), py::arg("n_blades"), py::arg("ibpa"), py::arg("vorticity"),
        py::arg("pressure_upstream"), py::arg("pressure_downstream"), py::arg("std_dev"), py::arg("n_samples") = 100,
        py::arg("seed") = 0, py::arg("distribution") = "normal", py::arg("threads") = 1,
        py::arg("coupling_neighbours") = -1, py::arg("solver") = "auto", py::arg("check_stability") = true,
        py::arg("n_points") = 0, py::arg("kernel") = "auto", py::arg("aero_samples") = -1,
        py::arg("interpolation_tol") = 1e-9);

    py::class_<tf::Crossing>(m, "Crossing", "A crossing of a blade mode with an engine-order line.")
        .def_readonly("mode", &tf::Crossing::mode)
        .def_readonly("engine_order", &tf::Crossing::engine_order)
        .def_readonly("nodal_diameter", &tf::Crossing::nodal_diameter)
        .def_readonly("ibpa", &tf::Crossing::ibpa)
        .def_readonly("rpm", &tf::Crossing::rpm)
        .def_readonly("frequency_hz", &tf::Crossing::frequency_hz)
        .def_readonly("converged", &tf::Crossing::converged)
        .def_readonly("eigenvalue", &tf::Crossing::eigenvalue)
        .def_readonly("damping_ratio", &tf::Crossing::damping_ratio)
        .def_readonly("has_response", &tf::Crossing::has_response)
        .def_readonly("peak_amplitude", &tf::Crossing::peak_amplitude)
        .def_readonly("peak_frequency_hz", &tf::Crossing::peak_frequency_hz)
        .def_readonly("message", &tf::Crossing::message);

    py::class_<tf::CampbellResult>(m, "CampbellResult", "Campbell diagram with engine-order crossings.")
        .def_readonly("rpm", &tf::CampbellResult::rpm)
        .def_readonly("frequency_hz", &tf::CampbellResult::frequency_hz)
        .def_readonly("engine_orders", &tf::CampbellResult::engine_orders)
        .def_readonly("n_blades", &tf::CampbellResult::n_blades)
        .def_readonly("rotation", &tf::CampbellResult::rotation)
        .def_readonly("crossings", &tf::CampbellResult::crossings);

    m.def(
        "resonance_crossings",
        [](const fl::RotorBlade& blade, const std::vector<double>& rpm, const std::vector<int>& engine_orders,
           std::vector<cd> vorticity, std::vector<cd> pressure_upstream, std::vector<cd> pressure_downstream,
           int rotation, int response_points, double min_band, int threads, int n_points, const std::string& kernel) {
            tf::CrossingOptions o;
            o.rotation = rotation;
            o.response_points = response_points;
            o.min_band = min_band;
            o.forced = options(-1, "auto", threads, false, n_points, kernel, -1, 1e-9);
            o.validate();
            const tf::Excitation ex =
                excitation(std::move(vorticity), std::move(pressure_upstream), std::move(pressure_downstream));
            py::gil_scoped_release release;
            return tf::resonance_crossings(blade, rpm, engine_orders, ex, o);
        },
        py::arg("blade"), py::arg("rpm"), py::arg("engine_orders"), py::arg("vorticity"), py::arg("pressure_upstream"),
        py::arg("pressure_downstream"), py::arg("rotation") = 0, py::arg("response_points") = 201,
        py::arg("min_band") = 0.005, py::arg("threads") = 1, py::arg("n_points") = 0, py::arg("kernel") = "auto");
}
