// Bindings of include/turboflutter/cascade/linsub.hpp into turboflutter._core.cascade.
// Radians here (as in C++); turboflutter/cascade.py is the degree-based public API.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <turboflutter/cascade/linsub.hpp>

#include <complex>
#include <cstddef>
#include <vector>

namespace py = pybind11;

namespace {

namespace tc = turboflutter::cascade;

// (n_ibpa, n_lambda, 5, 5) complex128, C order, from linsub_grid's flat i_ibpa * n_lambda + i_lambda.
py::array_t<std::complex<double>> grid_to_array(const std::vector<tc::Coeff5>& mats, std::size_t n_ibpa,
                                                std::size_t n_lambda) {
    py::array_t<std::complex<double>> out({n_ibpa, n_lambda, std::size_t{5}, std::size_t{5}});
    auto v = out.mutable_unchecked<4>();
    for (std::size_t i = 0; i < n_ibpa; ++i)
        for (std::size_t j = 0; j < n_lambda; ++j) {
            const tc::Coeff5& c = mats[i * n_lambda + j];
            for (py::ssize_t r = 0; r < 5; ++r)
                for (py::ssize_t k = 0; k < 5; ++k)
                    v(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j), r, k) = c(r, k);
        }
    return out;
}

}  // namespace

void bind_cascade(py::module_& m) {
    m.doc() = "Linearized subsonic flat-plate cascade (LINSUB), radians; see turboflutter.cascade.";

    py::enum_<tc::Kernel>(m, "Kernel", "Kernel function evaluating the induced upwash.")
        .value("auto", tc::Kernel::Auto, "Smith's series, Whitehead's closed form at M = 0, sigma = 0")
        .value("smith", tc::Kernel::Smith, "Smith's compressible wave series")
        .value("whitehead", tc::Kernel::Whitehead, "Whitehead's incompressible closed form (M = 0)");

    m.def("parse_kernel", &tc::parse_kernel, py::arg("name"),
          "Kernel from 'auto' | 'smith' | 'whitehead'; ValueError otherwise.");
    m.def("kernel_name", &tc::kernel_name, py::arg("kernel"), "Lower-case name of a kernel.");
    m.def("default_n_points", &tc::default_n_points, py::arg("reduced_frequency"), py::arg("mach") = 0.0,
          "Collocation points of an open cascade: ceil(9 + 1.25 lambda / (1 - M^2)), in [8, 1024].");
    m.attr("kSolveTimeBound") = tc::kSolveTimeBound;
    m.def("linsub_cost_estimate", &tc::linsub_cost_estimate, py::arg("params"),
          "Estimated wall time [s] of linsub(params) on the reference machine.");
    m.def("default_n_points_for", &tc::default_n_points_for, py::arg("params"),
          "Collocation points used when n_points = 0: default_n_points(lambda, M), raised for tight cascades.");
    m.def("wrap_ibpa", &tc::wrap_ibpa, py::arg("sigma"), "Wrap an angle [rad] to (-pi, pi].");

    py::class_<tc::CascadeParams>(m, "CascadeParams", "Inputs of one cascade solve (angles in radians).")
        .def(py::init<>())
        .def_readwrite("gap_chord", &tc::CascadeParams::gap_chord, "s/c, > 0")
        .def_readwrite("stagger", &tc::CascadeParams::stagger, "theta [rad], |theta| < pi/2")
        .def_readwrite("mach", &tc::CascadeParams::mach, "0 <= M < 1")
        .def_readwrite("reduced_frequency", &tc::CascadeParams::reduced_frequency, "lambda = w c / U >= 0")
        .def_readwrite("ibpa", &tc::CascadeParams::ibpa, "sigma [rad], finite")
        .def_readwrite("n_points", &tc::CascadeParams::n_points, "collocation points (>= 2); 0: default")
        .def_readwrite("pitch_axis", &tc::CascadeParams::pitch_axis, "pitch/moment axis, chord fraction")
        .def_readwrite("kernel", &tc::CascadeParams::kernel)
        .def_readwrite("series_tol", &tc::CascadeParams::series_tol,
                       "relative summation target of the kernel series, in [1e-13, 1e-6]")
        .def_readwrite("allow_slow", &tc::CascadeParams::allow_slow,
                       "accept solves estimated above kSolveTimeBound (see linsub_cost_estimate)")
        .def("validate", &tc::CascadeParams::validate, "Raise ValueError for invalid inputs.")
        .def("__repr__", [](const tc::CascadeParams& p) {
            return py::str("CascadeParams(gap_chord={}, stagger={}, mach={}, reduced_frequency={}, ibpa={}, "
                           "n_points={}, pitch_axis={}, kernel='{}', series_tol={})")
                .format(p.gap_chord, p.stagger, p.mach, p.reduced_frequency, p.ibpa, p.n_points,
                        p.pitch_axis, tc::kernel_name(p.kernel), p.series_tol);
        });

    py::class_<tc::CascadeResult>(m, "CascadeResult", R"doc(Result of one cascade solve (read-only).

Attributes
----------
coefficients : numpy.ndarray
    complex128 array of shape (5, 5), LINSUB's coefficient matrix (see turboflutter.cascade for
    the order of rows and columns and their normalisation).
waves_propagate : bool
    True when the r = 0 acoustic waves propagate (IBPA between the two resonances); else rows
    and columns 3-4 of `coefficients` are exactly zero.
resonance_ibpa_deg : tuple of float
    The two acoustic-resonance IBPAs (lower, upper) in degrees (``resonance_ibpa_lower`` /
    ``resonance_ibpa_upper``: radians).
n_points : int
    Number of collocation points used.
kernel : str
    Kernel actually used: ``"smith"`` or ``"whitehead"`` (``kernel_used``: the enum).
series_terms : int
    Kernel series terms evaluated (all matrix entries together).
)doc")
        .def_property_readonly("coefficients",
                               [](const tc::CascadeResult& r) {
                                   return Eigen::Matrix<std::complex<double>, 5, 5, Eigen::RowMajor>(r.coefficients);
                               },
                               "complex (5, 5) LINSUB matrix (a new array)")
        .def_readonly("waves_propagate", &tc::CascadeResult::waves_propagate)
        .def_readonly("resonance_ibpa_lower", &tc::CascadeResult::resonance_ibpa_lower)
        .def_readonly("resonance_ibpa_upper", &tc::CascadeResult::resonance_ibpa_upper)
        .def_property_readonly("resonance_ibpa_deg",
                               [](const tc::CascadeResult& r) {
                                   constexpr double deg = 57.29577951308232;
                                   return py::make_tuple(r.resonance_ibpa_lower * deg, r.resonance_ibpa_upper * deg);
                               })
        .def_readonly("n_points", &tc::CascadeResult::n_points)
        .def_readonly("kernel_used", &tc::CascadeResult::kernel_used)
        .def_property_readonly("kernel", [](const tc::CascadeResult& r) { return tc::kernel_name(r.kernel_used); })
        .def_readonly("series_terms", &tc::CascadeResult::series_terms)
        .def("__repr__", [](const tc::CascadeResult& r) {
            return py::str("CascadeResult(n_points={}, kernel='{}', waves_propagate={})")
                .format(r.n_points, tc::kernel_name(r.kernel_used), r.waves_propagate);
        });

    m.def("resonance_ibpa", &tc::resonance_ibpa, py::arg("gap_chord"), py::arg("stagger"), py::arg("mach"),
          py::arg("reduced_frequency"), "The two r = 0 acoustic resonance IBPAs [rad], lower first.");

    m.def("linsub", &tc::linsub, py::arg("params"), py::call_guard<py::gil_scoped_release>(),
          "Solve one cascade problem: the full 5x5 LINSUB coefficient matrix.");

    m.def("aero_matrix", &tc::aero_matrix, py::arg("params"), py::call_guard<py::gil_scoped_release>(),
          "Conventional aerodynamic matrix H_am (2x2) of eq. 4.14 about params.pitch_axis.");

    m.def(
        "linsub_grid",
        [](const tc::CascadeParams& base, std::vector<double> ibpa, std::vector<double> reduced_frequency,
           int threads) {
            std::vector<tc::Coeff5> mats;
            {
                py::gil_scoped_release release;
                mats = tc::linsub_grid(base, ibpa, reduced_frequency, threads);
            }
            if (mats.size() != ibpa.size() * reduced_frequency.size())
                throw std::runtime_error("linsub_grid returned an unexpected number of matrices");
            return grid_to_array(mats, ibpa.size(), reduced_frequency.size());
        },
        py::arg("base"), py::arg("ibpa"), py::arg("reduced_frequency"), py::arg("threads") = 1,
        "Solve over an IBPA x reduced-frequency grid: complex array (n_ibpa, n_lambda, 5, 5). "
        "Releases the GIL.");
}
