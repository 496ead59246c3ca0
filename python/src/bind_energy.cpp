// Bindings of include/turboflutter/energy.hpp into turboflutter._core.energy.
// Radians here (as in C++); turboflutter/energy.py is the degree-based, broadcasting public API.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <turboflutter/core/error.hpp>
#include <turboflutter/energy.hpp>

#include <complex>
#include <string>

namespace py = pybind11;

namespace {

namespace te = turboflutter::energy;
using cd = std::complex<double>;
using RowsX4 = Eigen::Matrix<cd, Eigen::Dynamic, 4, Eigen::RowMajor>;

// Length check of the flat (already broadcast) arrays handed over by energy.py.
void same_length(Eigen::Index n, Eigen::Index len, const char* name) {
    if (len != n) {
        throw turboflutter::InvalidArgument(std::string(name) + " must have length " + std::to_string(n) +
                                            ", got " + std::to_string(len));
    }
}

Eigen::Matrix2cd block(const RowsX4& c, Eigen::Index i) {
    Eigen::Matrix2cd m;
    m << c(i, 0), c(i, 1), c(i, 2), c(i, 3);
    return m;
}

}  // namespace

void bind_energy(py::module_& m) {
    m.doc() = "Assumed-mode energy method: work per cycle and aerodynamic damping (radians).";
    py::enum_<te::Mode>(m, "Mode", "Pure single-degree-of-freedom mode.")
        .value("plunge", te::Mode::Plunge, "bending y (normalised by |plunge| in chords)")
        .value("pitch", te::Mode::Pitch, "torsion theta (normalised by |pitch| in radians)");
    m.def("parse_mode", &te::parse_mode, py::arg("name"),
          "Mode from 'plunge' | 'pitch' (also 'bending' | 'torsion'); ValueError otherwise.");
    m.def("mode_name", &te::mode_name, py::arg("mode"));

    py::class_<te::Motion>(m, "Motion",
                           "Harmonic motion, Standard-Configuration convention: plunge y [chords] of the "
                           "pitch axis along +y, torsion theta [rad] nose up (alpha = -theta).")
        .def(py::init<>())
        .def(py::init([](cd plunge, cd pitch, double pitch_axis) {
                 te::Motion mo;
                 mo.plunge = plunge;
                 mo.pitch = pitch;
                 mo.pitch_axis = pitch_axis;
                 return mo;
             }),
             py::arg("plunge") = cd(0.0), py::arg("pitch") = cd(0.0), py::arg("pitch_axis") = 0.5)
        .def_readwrite("plunge", &te::Motion::plunge)
        .def_readwrite("pitch", &te::Motion::pitch)
        .def_readwrite("pitch_axis", &te::Motion::pitch_axis)
        .def("validate", &te::Motion::validate);

    // ---- scalar functions on one given coefficient matrix (2x2 or 5x5) ----
    m.def("work_matrix", &te::work_matrix, py::arg("coefficients"), py::arg("reduced_frequency"),
          py::arg("pitch_axis"), py::arg("coefficient_axis"),
          "Hermitian A with C_w = pi q^H A q, q = (plunge, pitch).");
    m.def("work_per_cycle",
          py::overload_cast<const Eigen::Ref<const Eigen::MatrixXcd>&, double, const te::Motion&, double>(
              &te::work_per_cycle),
          py::arg("coefficients"), py::arg("reduced_frequency"), py::arg("motion"), py::arg("coefficient_axis"),
          "C_w in closed form.");
    m.def("work_per_cycle_integrated", &te::work_per_cycle_integrated, py::arg("coefficients"),
          py::arg("reduced_frequency"), py::arg("motion"), py::arg("coefficient_axis"), py::arg("n_steps") = 64,
          "C_w by time integration of the real signals over one cycle.");
    m.def("aerodynamic_damping",
          py::overload_cast<const Eigen::Ref<const Eigen::MatrixXcd>&, double, te::Mode, double, double>(
              &te::aerodynamic_damping),
          py::arg("coefficients"), py::arg("reduced_frequency"), py::arg("mode"), py::arg("pitch_axis"),
          py::arg("coefficient_axis"), "Pure-mode damping in closed form.");
    m.def("damping_from_work", &te::damping_from_work, py::arg("work"), py::arg("amplitude"),
          "Xi = -work / (pi amplitude^2).");

    // ---- vectorised over n coefficient blocks (rows [C00, C01, C10, C11]); arrays of length n ----
    m.def(
        "work_per_cycle_blocks",
        [](const Eigen::Ref<const RowsX4>& c, const Eigen::Ref<const Eigen::ArrayXd>& lam,
           const Eigen::Ref<const Eigen::ArrayXcd>& plunge, const Eigen::Ref<const Eigen::ArrayXcd>& pitch,
           const Eigen::Ref<const Eigen::ArrayXd>& pitch_axis, const Eigen::Ref<const Eigen::ArrayXd>& coeff_axis,
           int n_steps) {
            const Eigen::Index n = c.rows();
            same_length(n, lam.size(), "reduced_frequency");
            same_length(n, plunge.size(), "plunge");
            same_length(n, pitch.size(), "pitch");
            same_length(n, pitch_axis.size(), "pitch_axis");
            same_length(n, coeff_axis.size(), "coefficient_axis");
            Eigen::ArrayXd out(n);
            for (Eigen::Index i = 0; i < n; ++i) {
                te::Motion mo;
                mo.plunge = plunge(i);
                mo.pitch = pitch(i);
                mo.pitch_axis = pitch_axis(i);
                const Eigen::Matrix2cd b = block(c, i);
                out(i) = n_steps == 0 ? te::work_per_cycle(b, lam(i), mo, coeff_axis(i))
                                      : te::work_per_cycle_integrated(b, lam(i), mo, coeff_axis(i), n_steps);
            }
            return out;
        },
        py::arg("blocks"), py::arg("reduced_frequency"), py::arg("plunge"), py::arg("pitch"), py::arg("pitch_axis"),
        py::arg("coefficient_axis"), py::arg("n_steps") = 0,
        "C_w for n coefficient blocks; n_steps = 0: closed form, else time integration with n_steps instants.");
    m.def(
        "damping_blocks",
        [](const Eigen::Ref<const RowsX4>& c, const Eigen::Ref<const Eigen::ArrayXd>& lam, te::Mode mode,
           const Eigen::Ref<const Eigen::ArrayXd>& pitch_axis, const Eigen::Ref<const Eigen::ArrayXd>& coeff_axis) {
            const Eigen::Index n = c.rows();
            same_length(n, lam.size(), "reduced_frequency");
            same_length(n, pitch_axis.size(), "pitch_axis");
            same_length(n, coeff_axis.size(), "coefficient_axis");
            Eigen::ArrayXd out(n);
            for (Eigen::Index i = 0; i < n; ++i)
                out(i) = te::aerodynamic_damping(block(c, i), lam(i), mode, pitch_axis(i), coeff_axis(i));
            return out;
        },
        py::arg("blocks"), py::arg("reduced_frequency"), py::arg("mode"), py::arg("pitch_axis"),
        py::arg("coefficient_axis"), "Pure-mode damping for n coefficient blocks (closed form).");
    m.def(
        "work_matrix_blocks",
        [](const Eigen::Ref<const RowsX4>& c, const Eigen::Ref<const Eigen::ArrayXd>& lam,
           const Eigen::Ref<const Eigen::ArrayXd>& pitch_axis, const Eigen::Ref<const Eigen::ArrayXd>& coeff_axis) {
            const Eigen::Index n = c.rows();
            same_length(n, lam.size(), "reduced_frequency");
            same_length(n, pitch_axis.size(), "pitch_axis");
            same_length(n, coeff_axis.size(), "coefficient_axis");
            RowsX4 out(n, 4);
            for (Eigen::Index i = 0; i < n; ++i) {
                const Eigen::Matrix2cd a = te::work_matrix(block(c, i), lam(i), pitch_axis(i), coeff_axis(i));
                out.row(i) << a(0, 0), a(0, 1), a(1, 0), a(1, 1);
            }
            return out;
        },
        py::arg("blocks"), py::arg("reduced_frequency"), py::arg("pitch_axis"), py::arg("coefficient_axis"),
        "Work matrices of n coefficient blocks, rows [A00, A01, A10, A11].");

    namespace tc = turboflutter::cascade;

    auto make_sweep = [](const Eigen::Ref<const Eigen::ArrayXd>& gap, const Eigen::Ref<const Eigen::ArrayXd>& stagger,
                         const Eigen::Ref<const Eigen::ArrayXd>& mach, const Eigen::Ref<const Eigen::ArrayXd>& lam,
                         const Eigen::Ref<const Eigen::ArrayXd>& ibpa, const Eigen::Ref<const Eigen::ArrayXd>& axis,
                         int n_points, const std::string& kernel) {
        te::CascadeSweep s;
        s.gap_chord = gap;
        s.stagger = stagger;
        s.mach = mach;
        s.reduced_frequency = lam;
        s.ibpa = ibpa;
        s.pitch_axis = axis;
        s.n_points = n_points;
        s.kernel = tc::parse_kernel(kernel);
        return s;
    };

    m.def(
        "damping_sweep",
        [make_sweep](const Eigen::Ref<const Eigen::ArrayXd>& gap, const Eigen::Ref<const Eigen::ArrayXd>& stagger,
                     const Eigen::Ref<const Eigen::ArrayXd>& mach, const Eigen::Ref<const Eigen::ArrayXd>& lam,
                     const Eigen::Ref<const Eigen::ArrayXd>& ibpa, const Eigen::Ref<const Eigen::ArrayXd>& axis,
                     te::Mode mode, int n_points, const std::string& kernel, int threads) {
            const te::CascadeSweep s = make_sweep(gap, stagger, mach, lam, ibpa, axis, n_points, kernel);
            py::gil_scoped_release release;
            return te::aerodynamic_damping(s, mode, threads);
        },
        py::arg("gap_chord"), py::arg("stagger"), py::arg("mach"), py::arg("reduced_frequency"), py::arg("ibpa"),
        py::arg("pitch_axis"), py::arg("mode"), py::arg("n_points") = 0, py::arg("kernel") = "auto",
        py::arg("threads") = 1,
        "Pure-mode damping at every point (arrays of length n or 1, radians). Releases the GIL.");
    m.def(
        "work_sweep",
        [make_sweep](const Eigen::Ref<const Eigen::ArrayXd>& gap, const Eigen::Ref<const Eigen::ArrayXd>& stagger,
                     const Eigen::Ref<const Eigen::ArrayXd>& mach, const Eigen::Ref<const Eigen::ArrayXd>& lam,
                     const Eigen::Ref<const Eigen::ArrayXd>& ibpa, const Eigen::Ref<const Eigen::ArrayXd>& axis,
                     const Eigen::Ref<const Eigen::ArrayXcd>& plunge, const Eigen::Ref<const Eigen::ArrayXcd>& pitch,
                     int n_points, const std::string& kernel, int threads) {
            const te::CascadeSweep s = make_sweep(gap, stagger, mach, lam, ibpa, axis, n_points, kernel);
            py::gil_scoped_release release;
            return te::work_per_cycle(s, plunge, pitch, threads);
        },
        py::arg("gap_chord"), py::arg("stagger"), py::arg("mach"), py::arg("reduced_frequency"), py::arg("ibpa"),
        py::arg("pitch_axis"), py::arg("plunge"), py::arg("pitch"), py::arg("n_points") = 0,
        py::arg("kernel") = "auto", py::arg("threads") = 1,
        "C_w of the combined mode at every point (arrays of length n or 1, radians). Releases the GIL.");
    m.def(
        "damping_grid",
        [](const tc::CascadeParams& base, const Eigen::Ref<const Eigen::ArrayXd>& ibpa,
           const Eigen::Ref<const Eigen::ArrayXd>& lam, te::Mode mode, int threads) {
            py::gil_scoped_release release;
            return te::damping_grid(base, ibpa, lam, mode, threads);
        },
        py::arg("base"), py::arg("ibpa"), py::arg("reduced_frequency"), py::arg("mode"), py::arg("threads") = 1,
        "Damping over the IBPA x reduced-frequency grid (n_ibpa, n_lambda). Releases the GIL.");
}
