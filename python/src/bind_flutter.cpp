// Bindings of include/turboflutter/flutter.hpp into turboflutter._core.flutter.
// Radians here (as in C++); turboflutter/flutter.py is the degree-based public API.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <turboflutter/core/error.hpp>
#include <turboflutter/flutter.hpp>

#include "aero_arg.hpp"

#include <complex>
#include <memory>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace {

namespace tf = turboflutter::flutter;
using cd = std::complex<double>;

using turboflutter_py::make_aero;
using turboflutter_py::share;

tf::ModelBuilder make_builder(const py::function& f) {
    auto fn = share(f);
    return [fn](double p) -> tf::BladeModel {
        py::gil_scoped_acquire gil;
        try {
            return (*fn)(p).cast<tf::BladeModel>();
        } catch (py::error_already_set& e) {
            // a ValueError (e.g. the library's own check of the model it built) stays a ValueError
            if (e.matches(PyExc_ValueError)) throw turboflutter::InvalidArgument(std::string("model builder raised: ") + e.what());
            throw std::runtime_error(std::string("model builder raised: ") + e.what());
        } catch (py::cast_error&) {
            throw turboflutter::InvalidArgument("model builder must return a turboflutter._core.flutter.BladeModel");
        }
    };
}

tf::PkOptions pk_options(double tol, int max_iter, int threads, bool secant, bool track, const std::string& sel) {
    tf::PkOptions o;
    o.tol = tol;
    o.max_iter = max_iter;
    o.threads = threads;
    o.secant = secant;
    o.track = track;
    if (sel == "frequency")
        o.selection = tf::RootSelection::Frequency;
    else if (sel == "mac")
        o.selection = tf::RootSelection::Mac;
    else
        throw turboflutter::InvalidArgument("selection must be 'frequency' or 'mac', got '" + sel + "'");
    return o;
}

// PkResult -> dict of numpy arrays
py::dict pk_to_dict(const tf::PkResult& r) {
    const auto n = static_cast<py::ssize_t>(r.ibpa.size());
    const py::ssize_t p = r.n_modes, m = r.n_strips;
    py::array_t<cd> ev({n, p}), vec({n, p, p});
    py::array_t<double> zeta({n, p}), fhz({n, p}), lam({n, p, m}), res({n, p});
    py::array_t<bool> conv({n, p});
    py::array_t<int> it({n, p}), start({n, p});
    py::list messages;
    auto e = ev.mutable_unchecked<2>();
    auto v = vec.mutable_unchecked<3>();
    auto z = zeta.mutable_unchecked<2>();
    auto f = fhz.mutable_unchecked<2>();
    auto l = lam.mutable_unchecked<3>();
    auto rs = res.mutable_unchecked<2>();
    auto c = conv.mutable_unchecked<2>();
    auto iv = it.mutable_unchecked<2>();
    auto sm = start.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
        py::list row;
        for (py::ssize_t k = 0; k < p; ++k) {
            const tf::PkRoot& q = r.root(static_cast<int>(i), static_cast<int>(k));
            e(i, k) = q.eigenvalue;
            z(i, k) = q.damping_ratio;
            f(i, k) = q.frequency_hz;
            rs(i, k) = q.residual;
            c(i, k) = q.converged;
            iv(i, k) = q.iterations;
            sm(i, k) = q.start_mode;
            for (py::ssize_t j = 0; j < p; ++j)
                v(i, k, j) = q.eigenvector.size() == p ? q.eigenvector(j) : cd(NAN, NAN);
            for (py::ssize_t j = 0; j < m; ++j) l(i, k, j) = q.reduced_frequency.size() == m ? q.reduced_frequency(j) : NAN;
            row.append(q.message);
        }
        messages.append(row);
    }
    py::dict d;
    d["ibpa"] = r.ibpa;
    d["eigenvalues"] = ev;
    d["eigenvectors"] = vec;
    d["damping_ratio"] = zeta;
    d["frequency_hz"] = fhz;
    d["reduced_frequency"] = lam;
    d["residuals"] = res;
    d["converged_roots"] = conv;
    d["iterations_roots"] = it;
    d["start_mode"] = start;
    d["messages"] = messages;
    d["converged"] = r.converged;
    d["iterations"] = r.iterations;
    d["residual"] = r.residual;
    d["message"] = r.message;
    d["mass_factor"] = r.mass_factor;
    return d;
}

py::dict crossing_to_dict(const tf::Crossing& c) {
    py::dict d;
    d["parameter"] = c.parameter;
    d["ibpa"] = c.ibpa;
    d["ibpa_index"] = c.ibpa_index;
    d["mode"] = c.mode;
    d["eigenvalue"] = c.eigenvalue;
    d["frequency_hz"] = c.frequency_hz;
    d["direction"] = c.direction;
    d["bracket_low"] = c.bracket_low;
    d["bracket_high"] = c.bracket_high;
    d["iterations"] = c.iterations;
    d["converged"] = c.converged;
    d["message"] = c.message;
    return d;
}

}  // namespace

static void bind_flutter_mistuned(py::module_& m);

void bind_flutter(py::module_& m) {
    m.doc() = "p-k flutter eigenvalues of blade rows: structure, strips, p-k, tracking, boundaries (radians).";

    py::class_<tf::StructuralModel>(m, "StructuralModel", "Modal M, K, C (P x P); empty damping means C = 0.")
        .def(py::init([](const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& damping) {
                 tf::StructuralModel s{mass, stiffness, damping};
                 s.validate();
                 return s;
             }),
             py::arg("mass"), py::arg("stiffness"), py::arg("damping") = Eigen::MatrixXd())
        .def_readwrite("mass", &tf::StructuralModel::mass)
        .def_readwrite("stiffness", &tf::StructuralModel::stiffness)
        .def_readwrite("damping", &tf::StructuralModel::damping)
        .def_property_readonly("n_modes", &tf::StructuralModel::n_modes)
        .def("validate", &tf::StructuralModel::validate);

    m.def("modal_structure", &tf::modal_structure, py::arg("modal_mass"), py::arg("frequency_hz"),
          py::arg("damping_ratio") = Eigen::VectorXd());

    py::class_<tf::StructuralTable>(m, "StructuralTable", "Structural models tabulated against rpm.")
        .def(py::init([](std::vector<double> rpm, std::vector<tf::StructuralModel> models) {
                 tf::StructuralTable t{std::move(rpm), std::move(models)};
                 t.validate();
                 return t;
             }),
             py::arg("rpm"), py::arg("models"))
        .def_readwrite("rpm", &tf::StructuralTable::rpm)
        .def_readwrite("models", &tf::StructuralTable::models)
        .def("at", &tf::StructuralTable::at, py::arg("rpm"));

    m.def("cantilever_bending_shape", py::vectorize(&tf::cantilever_bending_shape), py::arg("xi"));
    m.def("cantilever_torsion_shape", py::vectorize(&tf::cantilever_torsion_shape), py::arg("xi"));

    py::class_<tf::Strip>(m, "Strip", "One spanwise station (radians; see flutter/strip.hpp).")
        .def(py::init<>())
        .def_readwrite("chord", &tf::Strip::chord)
        .def_readwrite("span", &tf::Strip::span)
        .def_readwrite("gap_chord", &tf::Strip::gap_chord)
        .def_readwrite("stagger", &tf::Strip::stagger)
        .def_readwrite("mach", &tf::Strip::mach)
        .def_readwrite("velocity", &tf::Strip::velocity)
        .def_readwrite("density", &tf::Strip::density)
        .def_readwrite("pitch_axis", &tf::Strip::pitch_axis)
        .def_readwrite("mode_shape", &tf::Strip::mode_shape)
        .def_readwrite("radius", &tf::Strip::radius)
        .def_readwrite("incidence", &tf::Strip::incidence)
        .def("validate", &tf::Strip::validate, py::arg("index") = -1, py::arg("n_modes") = -1);

    m.def("gap_chord_from_radius", &tf::gap_chord_from_radius, py::arg("radius"), py::arg("n_blades"),
          py::arg("chord"));

    py::class_<tf::BladeModel>(m, "BladeModel", "Structure plus strips.")
        .def(py::init([](tf::StructuralModel s, std::vector<tf::Strip> strips) {
                 tf::BladeModel b{std::move(s), std::move(strips)};
                 b.validate();
                 return b;
             }),
             py::arg("structure"), py::arg("strips"))
        .def_readwrite("structure", &tf::BladeModel::structure)
        .def_readwrite("strips", &tf::BladeModel::strips)
        .def_property_readonly("n_modes", &tf::BladeModel::n_modes)
        .def_property_readonly("n_strips", &tf::BladeModel::n_strips)
        .def("validate", &tf::BladeModel::validate);

    py::class_<tf::SectionInertia>(m, "SectionInertia")
        .def(py::init([](double m_, double s_, double i_) { return tf::SectionInertia{m_, s_, i_}; }),
             py::arg("mass_per_length"), py::arg("static_moment"), py::arg("inertia"))
        .def_readwrite("mass_per_length", &tf::SectionInertia::mass_per_length)
        .def_readwrite("static_moment", &tf::SectionInertia::static_moment)
        .def_readwrite("inertia", &tf::SectionInertia::inertia);
    m.def("modal_mass", &tf::modal_mass, py::arg("strips"), py::arg("sections"));
    m.def("flat_plate_section", &tf::flat_plate_section, py::arg("material_density"), py::arg("thickness"),
          py::arg("chord"), py::arg("pitch_axis"));

    py::class_<tf::RotorStripsParams>(m, "RotorStripsParams", "Rotor operating point for eq. 6.3-6.6 (radians).")
        .def(py::init<>())
        .def_readwrite("radius", &tf::RotorStripsParams::radius)
        .def_readwrite("span", &tf::RotorStripsParams::span)
        .def_readwrite("chord", &tf::RotorStripsParams::chord)
        .def_readwrite("stagger", &tf::RotorStripsParams::stagger)
        .def_readwrite("n_blades", &tf::RotorStripsParams::n_blades)
        .def_readwrite("inflow_mach", &tf::RotorStripsParams::inflow_mach)
        .def_readwrite("flow_angle", &tf::RotorStripsParams::flow_angle)
        .def_readwrite("temperature", &tf::RotorStripsParams::temperature)
        .def_readwrite("density", &tf::RotorStripsParams::density)
        .def_readwrite("rpm", &tf::RotorStripsParams::rpm)
        .def_readwrite("pitch_axis", &tf::RotorStripsParams::pitch_axis)
        .def_readwrite("gamma", &tf::RotorStripsParams::gamma)
        .def_readwrite("gas_constant", &tf::RotorStripsParams::gas_constant)
        .def_readwrite("mode_shapes", &tf::RotorStripsParams::mode_shapes)
        .def("validate", &tf::RotorStripsParams::validate);
    m.def("rotor_strips", &tf::rotor_strips, py::arg("params"));
    m.def("sectional_velocity", &tf::sectional_velocity, py::arg("inflow_velocity"), py::arg("flow_angle"),
          py::arg("omega"), py::arg("radius"));

    py::class_<tf::RotorBlade>(m, "RotorBlade", "Rotor strips parameters plus a structural table.")
        .def(py::init([](tf::RotorStripsParams p, tf::StructuralTable t) {
                 p.validate();
                 t.validate();
                 return tf::RotorBlade{std::move(p), std::move(t)};
             }),
             py::arg("strips"), py::arg("structure"))
        .def_readwrite("strips", &tf::RotorBlade::strips)
        .def_readwrite("structure", &tf::RotorBlade::structure)
        .def("model", &tf::RotorBlade::model);

    m.def("theodorsen_function", &tf::theodorsen_function, py::arg("k"));
    m.def("theodorsen_coefficients", &tf::theodorsen_coefficients, py::arg("reduced_frequency"),
          py::arg("pitch_axis"));
    m.def("strip_force_matrix", &tf::strip_force_matrix, py::arg("strip"), py::arg("linsub_block"),
          py::arg("reduced_frequency"));
    m.def(
        "generalized_aero_force",
        [](const tf::BladeModel& model, double omega, double ibpa, const py::object& aero, int n_points,
           const std::string& kernel) {
            model.validate();
            turboflutter::detail::require(std::isfinite(omega) && omega > 0, "omega", "finite and > 0", omega);
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            py::gil_scoped_release release;
            return tf::generalized_aero_force(model, omega, ibpa, a);
        },
        py::arg("model"), py::arg("omega"), py::arg("ibpa"), py::arg("aero") = py::none(), py::arg("n_points") = 0,
        py::arg("kernel") = "auto");
    m.def(
        "structural_roots",
        [](const tf::StructuralModel& s) {
            Eigen::VectorXcd ev;
            Eigen::MatrixXcd vec;
            tf::structural_roots(s, ev, vec);
            return py::make_tuple(ev, vec);
        },
        py::arg("structure"));

    m.def(
        "pk",
        [](const tf::BladeModel& model, const std::vector<double>& ibpa, double tol, int max_iter, int threads,
           bool secant, bool track, const std::string& selection, const py::object& aero, int n_points,
           const std::string& kernel, const py::object& start) {
            tf::PkOptions o = pk_options(tol, max_iter, threads, secant, track, selection);
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            o.start_aero = turboflutter_py::make_start_aero(aero, n_points, kernel);
            const bool has_start = !start.is_none();
            const Eigen::MatrixXd w0 = has_start ? start.cast<Eigen::MatrixXd>() : Eigen::MatrixXd();
            tf::PkResult r;
            {
                py::gil_scoped_release release;
                r = has_start ? tf::pk(model, ibpa, o, a, w0) : tf::pk(model, ibpa, o, a);
            }
            return pk_to_dict(r);
        },
        py::arg("model"), py::arg("ibpa"), py::arg("tol") = 1e-8, py::arg("max_iter") = 50, py::arg("threads") = 1,
        py::arg("secant") = true, py::arg("track") = true, py::arg("selection") = "frequency",
        py::arg("aero") = py::none(), py::arg("n_points") = 0, py::arg("kernel") = "auto",
        py::arg("start_frequency") = py::none(),
        "p-k over the IBPAs (radians), optionally from given start frequencies (rad/s, NaN: the default "
        "start); returns a dict of numpy arrays (see turboflutter.flutter.pk).");

    m.def(
        "flutter_boundary",
        [](const py::object& model, const std::string& parameter, const std::vector<double>& values,
           const std::vector<double>& ibpa, double tol, int max_iter, bool secant, const std::string& selection,
           double xtol, int max_refine, int threads, const py::object& aero, int n_points, const std::string& kernel) {
            tf::ModelBuilder builder;
            if (py::isinstance<tf::BladeModel>(model)) {
                builder = tf::sweep_builder(model.cast<tf::BladeModel>(), tf::parse_sweep_parameter(parameter));
            } else if (py::isinstance<tf::RotorBlade>(model)) {
                builder = tf::sweep_builder(model.cast<tf::RotorBlade>(), tf::parse_sweep_parameter(parameter));
            } else if (PyCallable_Check(model.ptr())) {
                builder = make_builder(model.cast<py::function>());
            } else {
                throw turboflutter::InvalidArgument(
                    "model must be a BladeModel, a RotorBlade or a callable(parameter) -> BladeModel");
            }
            tf::BoundaryOptions o;
            o.pk = pk_options(tol, max_iter, 1, secant, true, selection);
            o.xtol = xtol;
            o.max_refine = max_refine;
            o.threads = threads;
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            o.pk.start_aero = turboflutter_py::make_start_aero(aero, n_points, kernel);
            tf::BoundaryResult r;
            {
                py::gil_scoped_release release;
                r = tf::flutter_boundary(builder, values, ibpa, o, a);
            }
            py::dict d;
            d["parameter"] = r.parameter;
            py::list sweep, crossings;
            for (const auto& s : r.sweep) sweep.append(pk_to_dict(s));
            for (const auto& c : r.crossings) crossings.append(crossing_to_dict(c));
            d["sweep"] = sweep;
            d["crossings"] = crossings;
            d["converged"] = r.converged;
            d["message"] = r.message;
            d["critical_parameter"] = r.critical_parameter();
            return d;
        },
        py::arg("model"), py::arg("parameter"), py::arg("values"), py::arg("ibpa"), py::arg("tol") = 1e-8,
        py::arg("max_iter") = 50, py::arg("secant") = true, py::arg("selection") = "frequency",
        py::arg("xtol") = 1e-6, py::arg("max_refine") = 60, py::arg("threads") = 1, py::arg("aero") = py::none(),
        py::arg("n_points") = 0, py::arg("kernel") = "auto");

    m.def(
        "mistuned_pk",
        [](const std::vector<tf::StructuralModel>& blades, const std::vector<tf::Strip>& strips, double tol,
           int max_iter, int threads, bool secant, const py::object& aero, int n_points, const std::string& kernel) {
            tf::MistunedRotor rotor{blades, strips};
            const tf::PkOptions o = pk_options(tol, max_iter, threads, secant, false, "frequency");
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            tf::MistunedPkResult r;
            {
                py::gil_scoped_release release;
                r = tf::mistuned_pk(rotor, o, a);
            }
            tf::PkResult flat;  // reuse the (n_ibpa = 1, P = N*P) array conversion
            flat.ibpa = {0.0};
            flat.n_modes = r.n_blades * r.n_modes;
            flat.n_strips = r.n_strips;
            flat.roots = r.roots;
            flat.converged = r.converged;
            flat.iterations = r.iterations;
            flat.residual = r.residual;
            flat.message = r.message;
            py::dict d = pk_to_dict(flat);
            d["n_blades"] = r.n_blades;
            d["n_modes"] = r.n_modes;
            return d;
        },
        py::arg("blades"), py::arg("strips"), py::arg("tol") = 1e-8, py::arg("max_iter") = 50, py::arg("threads") = 1,
        py::arg("secant") = true, py::arg("aero") = py::none(), py::arg("n_points") = 0, py::arg("kernel") = "auto");

    m.def("mac", &tf::mac, py::arg("a"), py::arg("b"));
    m.def("mac_matrix", &tf::mac_matrix, py::arg("reference"), py::arg("candidates"));
    m.def("assign_max", &tf::assign_max, py::arg("score"));
    bind_flutter_mistuned(m);
}

// Mistuned Monte Carlo and the frozen-frequency rotor matrix (include/turboflutter/flutter/mistuned.hpp).
static void bind_flutter_mistuned(py::module_& m) {
    py::class_<tf::MistunedMonteCarloResult>(m, "MistunedMonteCarloResult",
                                             "Per-sample least stable root of the mistuned p-k (radians).")
        .def_readonly("least_damping_ratio", &tf::MistunedMonteCarloResult::least_damping_ratio)
        .def_readonly("mode", &tf::MistunedMonteCarloResult::mode)
        .def_readonly("ibpa_content", &tf::MistunedMonteCarloResult::ibpa_content)
        .def_readonly("eigenvalue", &tf::MistunedMonteCarloResult::eigenvalue)
        .def_readonly("eigenvector", &tf::MistunedMonteCarloResult::eigenvector)
        .def_readonly("stiffness_mistuning", &tf::MistunedMonteCarloResult::stiffness_mistuning)
        .def_property_readonly("converged",
                               [](const tf::MistunedMonteCarloResult& r) {
                                   std::vector<bool> c(r.converged.begin(), r.converged.end());
                                   return c;
                               })
        .def_readonly("messages", &tf::MistunedMonteCarloResult::messages)
        .def_property_readonly("roots",
                               [](const tf::MistunedMonteCarloResult& r) {
                                   py::list out;
                                   for (const auto& x : r.roots) {
                                       py::dict d;
                                       Eigen::VectorXcd ev(static_cast<Eigen::Index>(x.roots.size()));
                                       Eigen::VectorXd z(ev.size());
                                       Eigen::VectorXi mult(ev.size());
                                       for (size_t i = 0; i < x.roots.size(); ++i) {
                                           ev(static_cast<Eigen::Index>(i)) = x.roots[i].eigenvalue;
                                           z(static_cast<Eigen::Index>(i)) = x.roots[i].damping_ratio;
                                           mult(static_cast<Eigen::Index>(i)) = x.roots[i].multiplicity;
                                       }
                                       d["eigenvalues"] = ev;
                                       d["damping_ratio"] = z;
                                       d["multiplicity"] = mult;
                                       d["wave"] = x.wave;
                                       d["ibpa_content"] = x.ibpa_content;
                                       d["converged"] = x.converged;
                                       d["message"] = x.message;
                                       out.append(d);
                                   }
                                   return out;
                               })
        .def_readonly("tuned_least_damping_ratio", &tf::MistunedMonteCarloResult::tuned_least_damping_ratio)
        .def_readonly("tuned_mode", &tf::MistunedMonteCarloResult::tuned_mode)
        .def_readonly("threads_used", &tf::MistunedMonteCarloResult::threads_used);
    m.def(
        "mistuned_monte_carlo",
        [](const tf::BladeModel& model, int n_blades, double frequency_std, double stiffness_std, int samples,
           std::uint64_t seed, int threads, bool keep_roots, const Eigen::MatrixXd& stiffness_mistuning, double tol,
           int max_iter, bool secant, const py::object& aero, int n_points, const std::string& kernel) {
            tf::MistunedMonteCarloParams p;
            p.blade = model;
            p.n_blades = n_blades;
            p.frequency_std = frequency_std;
            p.stiffness_std = stiffness_std;
            p.samples = samples;
            p.seed = seed;
            p.threads = threads;
            p.keep_roots = keep_roots;
            p.stiffness_mistuning = stiffness_mistuning;
            p.options = pk_options(tol, max_iter, 1, secant, false, "frequency");
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            py::gil_scoped_release release;
            return tf::mistuned_monte_carlo(p, a);
        },
        py::arg("model"), py::arg("n_blades"), py::arg("frequency_std") = 0.0, py::arg("stiffness_std") = 0.0,
        py::arg("samples") = 100, py::arg("seed") = 0, py::arg("threads") = 1, py::arg("keep_roots") = false,
        py::arg("stiffness_mistuning") = Eigen::MatrixXd(), py::arg("tol") = 1e-8, py::arg("max_iter") = 50,
        py::arg("secant") = true, py::arg("aero") = py::none(), py::arg("n_points") = 0, py::arg("kernel") = "auto");
    m.def(
        "rotor_aero_matrix",
        [](const tf::BladeModel& model, int n_blades, double omega, const py::object& aero, int n_points,
           const std::string& kernel, int threads) {
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            py::gil_scoped_release release;
            return tf::rotor_aero_matrix(model, n_blades, omega, a, threads);
        },
        py::arg("model"), py::arg("n_blades"), py::arg("omega"), py::arg("aero") = py::none(), py::arg("n_points") = 0,
        py::arg("kernel") = "auto", py::arg("threads") = 1);
    m.def("frequency_to_stiffness_mistuning", &tf::frequency_to_stiffness_mistuning, py::arg("delta"));
}
