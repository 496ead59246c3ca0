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
            turboflutter_py::rethrow_interrupt(e);
            // a ValueError (e.g. the library's own check of the model it built) stays a ValueError
            if (e.matches(PyExc_ValueError)) throw turboflutter::InvalidArgument(std::string("model builder raised: ") + turboflutter_py::error_line(e));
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

// PkOptions::scan from its Python name, and its bracket half-width
void set_scan(tf::PkOptions& o, const std::string& scan, double scan_width) {
    if (scan == "resonance")
        o.scan = tf::FixedPointScan::Resonance;
    else if (scan == "always")
        o.scan = tf::FixedPointScan::Always;
    else if (scan == "off")
        o.scan = tf::FixedPointScan::Off;
    else
        throw turboflutter::InvalidArgument("scan must be 'resonance', 'always' or 'off', got '" + scan + "'");
    o.scan_width = scan_width;
}

// Per root: the eigenvalues of its branch's fixed points (empty list when unique or not scanned).
py::list root_fixed_points(const std::vector<tf::PkRoot>& roots) {
    py::list out;
    for (const auto& q : roots) {
        py::array_t<cd> a(static_cast<py::ssize_t>(q.fixed_points.size()));
        auto v = a.mutable_unchecked<1>();
        for (py::ssize_t i = 0; i < v.shape(0); ++i) v(i) = q.fixed_points[static_cast<size_t>(i)];
        out.append(a);
    }
    return out;
}

constexpr double kDeg = 57.29577951308232;  // degrees per radian

// Per-root arrays of a set of roots laid out (rows x cols): a(i, k) = get(root(i, k)).
template <class T, class Roots, class Get>
py::array_t<T> root_array(const Roots& roots, py::ssize_t rows, py::ssize_t cols, Get get) {
    py::array_t<T> a({rows, cols});
    auto v = a.template mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < rows; ++i)
        for (py::ssize_t k = 0; k < cols; ++k) v(i, k) = get(roots[static_cast<size_t>(i * cols + k)]);
    return a;
}

// (rows, cols, n) array of a per-root vector (NaN where a root has none of length n)
template <class T, class Roots, class Get>
py::array_t<T> root_vectors(const Roots& roots, py::ssize_t rows, py::ssize_t cols, py::ssize_t n, Get get) {
    py::array_t<T> a({rows, cols, n});
    auto v = a.template mutable_unchecked<3>();
    for (py::ssize_t i = 0; i < rows; ++i)
        for (py::ssize_t k = 0; k < cols; ++k) {
            const auto& x = get(roots[static_cast<size_t>(i * cols + k)]);
            for (py::ssize_t j = 0; j < n; ++j) v(i, k, j) = x.size() == n ? T(x(j)) : T(NAN);
        }
    return a;
}

py::list root_messages(const std::vector<tf::PkRoot>& roots, py::ssize_t rows, py::ssize_t cols) {
    py::list out;
    for (py::ssize_t i = 0; i < rows; ++i) {
        py::list row;
        for (py::ssize_t k = 0; k < cols; ++k) row.append(roots[static_cast<size_t>(i * cols + k)].message);
        out.append(row);
    }
    return out;
}

py::ssize_t n_ibpa(const tf::PkResult& r) { return static_cast<py::ssize_t>(r.ibpa.size()); }

py::array_t<double> to_array(const std::vector<double>& v, double scale = 1.0) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    auto w = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < w.shape(0); ++i) w(i) = v[static_cast<size_t>(i)] * scale;
    return a;
}

// PkResult, read-only: every array property is a new numpy array (n_ibpa, P[, ...]).
void bind_pk_result(py::module_& m) {
    using R = tf::PkResult;
    using Root = tf::PkRoot;
    auto roots = [](const R& r, auto get) {
        return root_array<decltype(get(std::declval<const Root&>()))>(r.roots, n_ibpa(r), r.n_modes, get);
    };
    py::class_<R>(m, "PkResult", R"doc(p-k roots over ``n_ibpa`` IBPAs and ``P`` modes (read-only).

Attributes
----------
ibpa_deg : ndarray, shape (n_ibpa,)
    IBPAs [deg] in the order requested (``ibpa``: the same in radians).
eigenvalues : ndarray of complex, shape (n_ibpa, P)
    ``s`` [1/s], ``Im s > 0``.  A root that did not converge (``converged`` False) is NaN here
    and in ``damping_ratio``, ``frequency_hz``, ``reduced_frequency`` and ``eigenvectors``; its
    ``messages`` entry says why and keeps the last iterate.
damping_ratio, frequency_hz : ndarray, shape (n_ibpa, P)
    ``-Re s / |s|`` and ``Im s / (2 pi)``.
reduced_frequency : ndarray, shape (n_ibpa, P, M)
    Per-strip ``lambda_m = w c_m / V_m`` at each root.
eigenvectors : ndarray of complex, shape (n_ibpa, P, P)
    ``eigenvectors[i, k]`` is the modal vector of root ``k`` (unit norm, largest entry real).
converged, iterations, residual : ndarray, shape (n_ibpa, P)
    Per-root status, eigen-solves and relative frequency residual.
start_mode : ndarray of int, shape (n_ibpa, P)
    Structural mode each root's branch started from (columns are MAC-tracked modes).
messages : list of list of str
    Per-root messages (empty when converged).
all_converged : bool
message : str
    Summary of the non-converged roots.
mass_factor : ndarray, shape (P, P), or None
    Upper Cholesky factor ``L^T`` of the modal mass ``M = L L^T``: mode tracking compares
    eigenvectors by the mass-weighted MAC (the plain MAC of ``L^T a`` and ``L^T b``), which
    does not depend on how the modal coordinates are scaled.  None: the plain MAC.
multiplicity : ndarray of int, shape (n_ibpa, P)
    Fixed points of each branch's frequency iteration found by the scan (1: unique or not
    scanned); where > 1 the root returned is the least stable of them.
fixed_points : list of list of ndarray of complex
    ``fixed_points[i][k]``: the eigenvalues of all fixed points of that branch, by frequency
    (empty when ``multiplicity`` is 1).
scanned : ndarray of bool, shape (n_ibpa, P)
    The fixed-point scan ran on the branch (see ``scan`` of :func:`turboflutter.flutter.pk`).
non_unique : bool
    Some branch has more than one fixed point.
)doc")
        .def_property_readonly("ibpa", [](const R& r) { return to_array(r.ibpa); }, "IBPAs [rad]")
        .def_property_readonly("ibpa_deg", [](const R& r) { return to_array(r.ibpa, kDeg); }, "IBPAs [deg]")
        .def_property_readonly("n_ibpa", [](const R& r) { return n_ibpa(r); })
        .def_property_readonly("n_modes", [](const R& r) { return r.n_modes; })
        .def_property_readonly("n_strips", [](const R& r) { return r.n_strips; })
        .def_property_readonly("eigenvalues", [roots](const R& r) { return roots(r, [](const Root& q) { return q.eigenvalue; }); })
        .def_property_readonly("damping_ratio", [roots](const R& r) { return roots(r, [](const Root& q) { return q.damping_ratio; }); })
        .def_property_readonly("frequency_hz", [roots](const R& r) { return roots(r, [](const Root& q) { return q.frequency_hz; }); })
        .def_property_readonly("converged", [roots](const R& r) { return roots(r, [](const Root& q) { return q.converged; }); })
        .def_property_readonly("iterations", [roots](const R& r) { return roots(r, [](const Root& q) { return q.iterations; }); })
        .def_property_readonly("residual", [roots](const R& r) { return roots(r, [](const Root& q) { return q.residual; }); })
        .def_property_readonly("start_mode", [roots](const R& r) { return roots(r, [](const Root& q) { return q.start_mode; }); })
        .def_property_readonly("reduced_frequency", [](const R& r) {
            return root_vectors<double>(r.roots, n_ibpa(r), r.n_modes, r.n_strips,
                                        [](const Root& q) -> const Eigen::VectorXd& { return q.reduced_frequency; });
        })
        .def_property_readonly("eigenvectors", [](const R& r) {
            return root_vectors<cd>(r.roots, n_ibpa(r), r.n_modes, r.n_modes,
                                    [](const Root& q) -> const Eigen::VectorXcd& { return q.eigenvector; });
        })
        .def_property_readonly("messages", [](const R& r) { return root_messages(r.roots, n_ibpa(r), r.n_modes); })
        .def_property_readonly("all_converged", [](const R& r) { return r.converged; })
        .def_property_readonly("message", [](const R& r) { return r.message; })
        .def_property_readonly("multiplicity", [roots](const R& r) { return roots(r, [](const Root& q) { return q.multiplicity; }); })
        .def_property_readonly("scanned", [roots](const R& r) { return roots(r, [](const Root& q) { return q.scanned; }); })
        .def_property_readonly("fixed_points", [](const R& r) {
            const py::list flat = root_fixed_points(r.roots);
            py::list out;
            for (py::ssize_t i = 0; i < n_ibpa(r); ++i) {
                py::list row;
                for (int k = 0; k < r.n_modes; ++k) row.append(flat[static_cast<size_t>(i * r.n_modes + k)]);
                out.append(row);
            }
            return out;
        })
        .def_property_readonly("non_unique", [](const R& r) { return r.non_unique; })
        .def_property_readonly("mass_factor", [](const R& r) -> py::object {
            if (r.mass_factor.size() == 0) return py::none();
            return py::cast(r.mass_factor);
        })
        .def("__repr__", [](const R& r) {
            return py::str("PkResult(n_ibpa={}, P={}, M={}, all_converged={})")
                .format(n_ibpa(r), r.n_modes, r.n_strips, r.converged);
        });
}

void bind_boundary_result(py::module_& m) {
    using C = tf::Crossing;
    py::class_<C>(m, "Crossing", R"doc(A zero crossing of ``Re s`` (flutter onset when ``direction == +1``), read-only.

Attributes
----------
parameter : float
    Critical parameter value.
ibpa_deg : float
    IBPA [deg] (``ibpa``: radians); ``ibpa_index`` its index in the sweep's IBPAs.
mode : int
    Tracked mode label (column of the sweep results).
eigenvalue : complex
    Root at the critical value (``Re s ~ 0``); NaN unless ``converged``.
frequency_hz : float
    ``Im s / (2 pi)``; NaN unless ``converged``.
direction : int
    +1: becomes unstable with increasing parameter, -1: becomes stable.
bracket : tuple of float
    Final bracket ``(low, high)``.
iterations : int
    p-k solves in the refinement.
converged : bool
    Refined to ``xtol``.  False: the refinement stopped (reason in ``message``) and ``parameter``
    is the linear interpolation of ``Re s`` inside the final ``bracket`` (never a bracket end).
message : str
    Why the refinement stopped (empty when converged).
)doc")
        .def_property_readonly("parameter", [](const C& c) { return c.parameter; })
        .def_property_readonly("ibpa", [](const C& c) { return c.ibpa; })
        .def_property_readonly("ibpa_deg", [](const C& c) { return c.ibpa * kDeg; })
        .def_property_readonly("ibpa_index", [](const C& c) { return c.ibpa_index; })
        .def_property_readonly("mode", [](const C& c) { return c.mode; })
        .def_property_readonly("eigenvalue", [](const C& c) { return c.eigenvalue; })
        .def_property_readonly("frequency_hz", [](const C& c) { return c.frequency_hz; })
        .def_property_readonly("direction", [](const C& c) { return c.direction; })
        .def_property_readonly("bracket", [](const C& c) { return py::make_tuple(c.bracket_low, c.bracket_high); })
        .def_property_readonly("iterations", [](const C& c) { return c.iterations; })
        .def_property_readonly("converged", [](const C& c) { return c.converged; })
        .def_property_readonly("message", [](const C& c) { return c.message; })
        .def("__repr__", [](const C& c) {
            return py::str("Crossing(parameter={}, ibpa_deg={}, mode={}, direction={:+d}, frequency_hz={}, converged={})")
                .format(c.parameter, c.ibpa * kDeg, c.mode, c.direction, c.frequency_hz, c.converged);
        });

    using B = tf::BoundaryResult;
    py::class_<B>(m, "BoundaryResult", R"doc(Sweep result: tracked p-k results and every zero crossing of ``Re s`` (read-only).

Attributes
----------
parameter : ndarray
    Swept values.
sweep : list of PkResult
    One per value (modes tracked along the sweep by MAC).
crossings : list of Crossing
    Sorted by parameter.
critical_parameter : float
    Lowest value at which a root becomes unstable (NaN if none).
critical_converged : bool
    True when the crossing giving ``critical_parameter`` is refined to ``xtol``; False when it is
    an estimate inside its bracket (that crossing's ``message`` says why) or there is none.
converged : bool
    No failed point, every root of the sweep and every crossing converged.
message : str
    At most ten lines per kind of problem (failed points, points with unconverged roots,
    unrefined crossings), then the count of the others.
point_failed : ndarray of bool, shape (n_values,)
    True where the point could not be computed (the model is invalid there, e.g. a station at
    ``M >= 1`` or an rpm outside the structural table, or its p-k raised); its roots are NaN and
    not converged.  The other points are computed.
point_messages : list of str
    Per value, why it failed (one line; empty when fine).
)doc")
        .def_property_readonly("parameter", [](const B& b) { return to_array(b.parameter); })
        .def_property_readonly("sweep", [](const B& b) { return b.sweep; })
        .def_property_readonly("crossings", [](const B& b) { return b.crossings; })
        .def_property_readonly("critical_parameter", &B::critical_parameter)
        .def_property_readonly("critical_converged", &B::critical_converged)
        .def_property_readonly("point_failed", [](const B& b) {
            py::array_t<bool> a(static_cast<py::ssize_t>(b.point_failed.size()));
            for (size_t j = 0; j < b.point_failed.size(); ++j) a.mutable_data()[j] = b.point_failed[j];
            return a;
        })
        .def_property_readonly("point_messages", [](const B& b) { return b.point_messages; })
        .def_property_readonly("converged", [](const B& b) { return b.converged; })
        .def_property_readonly("message", [](const B& b) { return b.message; })
        .def(
            "real_part",
            [](const B& b) {
                const py::ssize_t n = static_cast<py::ssize_t>(b.sweep.size());
                const py::ssize_t ni = n ? n_ibpa(b.sweep[0]) : 0, p = n ? b.sweep[0].n_modes : 0;
                py::array_t<double> a({n, ni, p});
                auto v = a.mutable_unchecked<3>();
                for (py::ssize_t j = 0; j < n; ++j)
                    for (py::ssize_t i = 0; i < ni; ++i)
                        for (py::ssize_t k = 0; k < p; ++k)
                            v(j, i, k) = b.sweep[static_cast<size_t>(j)].root(static_cast<int>(i), static_cast<int>(k)).eigenvalue.real();
                return a;
            },
            "``Re s`` as an array of shape (n_values, n_ibpa, P).")
        .def("__repr__", [](const B& b) {
            return py::str("BoundaryResult(n_values={}, crossings={}, critical_parameter={}, converged={})")
                .format(b.parameter.size(), b.crossings.size(), b.critical_parameter(), b.converged);
        });
}

void bind_mistuned_result(py::module_& m) {
    using R = tf::MistunedPkResult;
    using Root = tf::PkRoot;
    auto col = [](const R& r, auto get) {
        auto a = root_array<decltype(get(std::declval<const Root&>()))>(r.roots, 1, static_cast<py::ssize_t>(r.roots.size()), get);
        return a.attr("reshape")(-1);
    };
    py::class_<R>(m, "MistunedPkResult", R"doc(p-k roots of a rotor in individual-blade coordinates (``N*P`` roots by frequency), read-only.

Attributes
----------
eigenvalues, damping_ratio, frequency_hz, converged, iterations, residual : ndarray, shape (N*P,)
reduced_frequency : ndarray, shape (N*P, M)
eigenvectors : ndarray of complex, shape (N*P, N*P)
    ``eigenvectors[r]`` is root r's vector, blade-major (entry ``j*P + p``: mode p of blade j).
messages : list of str
all_converged : bool
message : str
n_blades, n_modes, n_strips : int
wave : ndarray of int, shape (N*P,)
    The travelling wave n (IBPA ``360 n / N`` deg) of the tuned root each root's branch started from.
start_mode : ndarray of int, shape (N*P,)
    The mode family k of that tuned root.
ibpa_content : ndarray, shape (N*P, N)
    Per root, the fraction of its eigenvector's energy in each travelling wave (rows sum to 1).
least_stable : int
    Index of the converged root with the least damping ratio (-1: none).
multiplicity, scanned : ndarray, shape (N*P,)
    As in :class:`PkResult`, per root.
fixed_points : list of ndarray of complex
    Per root, the eigenvalues of all fixed points of its branch (empty when unique).
non_unique : bool
    Some branch has more than one fixed point.
tuned : PkResult
    The tuned reference p-k (the mean blade) at the N IBPAs.
collisions : int
    Branches restarted after ending on another branch's root.
continuation_steps : int
    Steps of the mistuning continuation (0: the direct start sufficed).
)doc")
        .def_property_readonly("n_blades", [](const R& r) { return r.n_blades; })
        .def_property_readonly("n_modes", [](const R& r) { return r.n_modes; })
        .def_property_readonly("n_strips", [](const R& r) { return r.n_strips; })
        .def_property_readonly("eigenvalues", [col](const R& r) { return col(r, [](const Root& q) { return q.eigenvalue; }); })
        .def_property_readonly("damping_ratio", [col](const R& r) { return col(r, [](const Root& q) { return q.damping_ratio; }); })
        .def_property_readonly("frequency_hz", [col](const R& r) { return col(r, [](const Root& q) { return q.frequency_hz; }); })
        .def_property_readonly("converged", [col](const R& r) { return col(r, [](const Root& q) { return q.converged; }); })
        .def_property_readonly("iterations", [col](const R& r) { return col(r, [](const Root& q) { return q.iterations; }); })
        .def_property_readonly("residual", [col](const R& r) { return col(r, [](const Root& q) { return q.residual; }); })
        .def_property_readonly("reduced_frequency", [](const R& r) {
            const auto n = static_cast<py::ssize_t>(r.roots.size());
            return root_vectors<double>(r.roots, 1, n, r.n_strips,
                                        [](const Root& q) -> const Eigen::VectorXd& { return q.reduced_frequency; })
                .attr("reshape")(n, r.n_strips);
        })
        .def_property_readonly("eigenvectors", [](const R& r) {
            const auto n = static_cast<py::ssize_t>(r.roots.size());
            return root_vectors<cd>(r.roots, 1, n, n, [](const Root& q) -> const Eigen::VectorXcd& { return q.eigenvector; })
                .attr("reshape")(n, n);
        })
        .def_property_readonly("messages", [](const R& r) {
            py::list out;
            for (const auto& q : r.roots) out.append(q.message);
            return out;
        })
        .def_property_readonly("all_converged", [](const R& r) { return r.converged; })
        .def_property_readonly("message", [](const R& r) { return r.message; })
        .def_property_readonly("wave", [](const R& r) {
            py::array_t<int> a(static_cast<py::ssize_t>(r.wave.size()));
            auto v = a.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < v.shape(0); ++i) v(i) = r.wave[static_cast<size_t>(i)];
            return a;
        })
        .def_property_readonly("start_mode", [col](const R& r) { return col(r, [](const Root& q) { return q.start_mode; }); })
        .def_property_readonly("ibpa_content", [](const R& r) { return r.ibpa_content; })
        .def_property_readonly("least_stable", [](const R& r) { return r.least_stable; })
        .def_property_readonly("multiplicity", [col](const R& r) { return col(r, [](const Root& q) { return q.multiplicity; }); })
        .def_property_readonly("scanned", [col](const R& r) { return col(r, [](const Root& q) { return q.scanned; }); })
        .def_property_readonly("fixed_points", [](const R& r) { return root_fixed_points(r.roots); })
        .def_property_readonly("non_unique", [](const R& r) { return r.non_unique; })
        .def_property_readonly("tuned", [](const R& r) { return r.tuned; })
        .def_property_readonly("collisions", [](const R& r) { return r.collisions; })
        .def_property_readonly("continuation_steps", [](const R& r) { return r.continuation_steps; })
        .def("__repr__", [](const R& r) {
            return py::str("MistunedPkResult(N={}, P={}, M={}, all_converged={})")
                .format(r.n_blades, r.n_modes, r.n_strips, r.converged);
        });
}

}  // namespace

static void bind_flutter_mistuned(py::module_& m);

void bind_flutter(py::module_& m) {
    m.doc() = "p-k flutter eigenvalues of blade rows: structure, strips, p-k, tracking, boundaries (radians).";
    bind_pk_result(m);
    bind_boundary_result(m);
    bind_mistuned_result(m);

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
           const std::string& kernel, const py::object& start, const std::string& scan, double scan_width) {
            tf::PkOptions o = pk_options(tol, max_iter, threads, secant, track, selection);
            set_scan(o, scan, scan_width);
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            o.start_aero = turboflutter_py::make_start_aero(aero, n_points, kernel);
            const bool has_start = !start.is_none();
            const Eigen::MatrixXd w0 = has_start ? start.cast<Eigen::MatrixXd>() : Eigen::MatrixXd();
            tf::PkResult r;
            {
                py::gil_scoped_release release;
                r = has_start ? tf::pk(model, ibpa, o, a, w0) : tf::pk(model, ibpa, o, a);
            }
            return r;
        },
        py::arg("model"), py::arg("ibpa"), py::arg("tol") = 1e-8, py::arg("max_iter") = 50, py::arg("threads") = 1,
        py::arg("secant") = true, py::arg("track") = true, py::arg("selection") = "frequency",
        py::arg("aero") = py::none(), py::arg("n_points") = 0, py::arg("kernel") = "auto",
        py::arg("start_frequency") = py::none(), py::arg("scan") = "resonance", py::arg("scan_width") = 0.03,
        "p-k over the IBPAs (radians), optionally from given start frequencies (rad/s, NaN: the default "
        "start); returns a PkResult (see turboflutter.flutter.pk).");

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
            return r;
        },
        py::arg("model"), py::arg("parameter"), py::arg("values"), py::arg("ibpa"), py::arg("tol") = 1e-8,
        py::arg("max_iter") = 50, py::arg("secant") = true, py::arg("selection") = "frequency",
        py::arg("xtol") = 1e-6, py::arg("max_refine") = 60, py::arg("threads") = 1, py::arg("aero") = py::none(),
        py::arg("n_points") = 0, py::arg("kernel") = "auto");

    m.def(
        "mistuned_pk",
        [](const std::vector<tf::StructuralModel>& blades, const std::vector<tf::Strip>& strips, double tol,
           int max_iter, int threads, bool secant, const py::object& aero, int n_points, const std::string& kernel,
           const std::string& scan, double scan_width) {
            tf::MistunedRotor rotor{blades, strips};
            tf::PkOptions o = pk_options(tol, max_iter, threads, secant, false, "frequency");
            set_scan(o, scan, scan_width);
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            tf::MistunedPkResult r;
            {
                py::gil_scoped_release release;
                r = tf::mistuned_pk(rotor, o, a);
            }
            return r;
        },
        py::arg("blades"), py::arg("strips"), py::arg("tol") = 1e-8, py::arg("max_iter") = 50, py::arg("threads") = 1,
        py::arg("secant") = true, py::arg("aero") = py::none(), py::arg("n_points") = 0, py::arg("kernel") = "auto",
        py::arg("scan") = "resonance", py::arg("scan_width") = 0.03);

    m.def(
        "track_sweep",
        [](std::vector<tf::PkResult> results) {
            tf::track_sweep(results);
            return results;
        },
        py::arg("results"),
        "Relabel a sweep of PkResults (same IBPAs and P) so that mode k follows its eigenvector; new results.");
    m.def("mac", &tf::mac, py::arg("a"), py::arg("b"));
    m.def("mac_matrix", &tf::mac_matrix, py::arg("reference"), py::arg("candidates"));
    m.def("assign_max", &tf::assign_max, py::arg("score"));
    bind_flutter_mistuned(m);
}

// Mistuned Monte Carlo and the frozen-frequency rotor matrix (include/turboflutter/flutter/mistuned.hpp).
static void bind_flutter_mistuned(py::module_& m) {
    using R = tf::MistunedMonteCarloResult;
    py::class_<R>(m, "MistunedMonteCarloResult", R"doc(Per-sample least stable root of the mistuned p-k (read-only).

Attributes
----------
least_damping_ratio : ndarray, shape (S,)
    Least damping ratio over the sample's ``N*P`` roots (NaN: no converged root).
mode : ndarray of int, shape (S,)
    Mode family k of that root (-1: none).
ibpa_content : ndarray, shape (S, N)
    Its energy fraction per travelling wave (IBPA ``360 n / N`` deg); rows sum to 1.
eigenvalue : ndarray of complex, shape (S,)
    Its eigenvalue ``s`` [1/s].
eigenvector : ndarray of complex, shape (S, N*P)
    Its eigenvector, blade-major (entry ``j*P + p``: mode p of blade j).
stiffness_mistuning : ndarray, shape (S, N)
    The applied ``K_j / K - 1`` (frequency draws converted).
converged : list of bool
    Every root of the sample converged.
messages : list of str
    Per sample (empty when converged).
roots : list of MistunedPkResult
    Every sample's result (empty unless ``keep_roots``).
tuned_least_damping_ratio : float
tuned_mode : int
    The least stable root of the tuned rotor (the zero-spread sample).
threads_used : int
)doc")
        .def_readonly("least_damping_ratio", &R::least_damping_ratio)
        .def_readonly("mode", &R::mode)
        .def_readonly("ibpa_content", &R::ibpa_content)
        .def_readonly("eigenvalue", &R::eigenvalue)
        .def_readonly("eigenvector", &R::eigenvector)
        .def_readonly("stiffness_mistuning", &R::stiffness_mistuning)
        .def_property_readonly("converged", [](const R& r) { return std::vector<bool>(r.converged.begin(), r.converged.end()); })
        .def_readonly("messages", &R::messages)
        .def_readonly("roots", &R::roots)
        .def_readonly("tuned_least_damping_ratio", &R::tuned_least_damping_ratio)
        .def_readonly("tuned_mode", &R::tuned_mode)
        .def_readonly("threads_used", &R::threads_used)
        .def("__repr__", [](const R& r) {
            return py::str("MistunedMonteCarloResult(samples={}, N={}, tuned_least_damping_ratio={})")
                .format(r.least_damping_ratio.size(), r.stiffness_mistuning.cols(), r.tuned_least_damping_ratio);
        });
    m.def(
        "mistuned_monte_carlo",
        [](const tf::BladeModel& model, int n_blades, double frequency_std, double stiffness_std, int samples,
           std::uint64_t seed, int threads, bool keep_roots, const Eigen::MatrixXd& stiffness_mistuning, double tol,
           int max_iter, bool secant, const py::object& aero, int n_points, const std::string& kernel,
           const std::string& scan, double scan_width) {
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
            set_scan(p.options, scan, scan_width);
            const tf::AeroProvider a = make_aero(aero, n_points, kernel);
            py::gil_scoped_release release;
            return tf::mistuned_monte_carlo(p, a);
        },
        py::arg("model"), py::arg("n_blades"), py::arg("frequency_std") = 0.0, py::arg("stiffness_std") = 0.0,
        py::arg("samples") = 100, py::arg("seed") = 0, py::arg("threads") = 1, py::arg("keep_roots") = false,
        py::arg("stiffness_mistuning") = Eigen::MatrixXd(), py::arg("tol") = 1e-8, py::arg("max_iter") = 50,
        py::arg("secant") = true, py::arg("aero") = py::none(), py::arg("n_points") = 0, py::arg("kernel") = "auto",
        py::arg("scan") = "resonance", py::arg("scan_width") = 0.03);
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
    m.def("measured_frequency_mistuning", &tf::measured_frequency_mistuning, py::arg("model"),
          py::arg("blade_frequency_hz"), py::arg("frequency_mode") = 0);
}
