// Shared by the bind files (internal): a Python callable shared between C++ threads, and the
// `aero` argument of the flutter and state-space functions as a turboflutter::flutter::AeroProvider.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <turboflutter/core/error.hpp>
#include <turboflutter/core/interrupt.hpp>
#include <turboflutter/flutter/aero.hpp>

#include <complex>
#include <memory>
#include <stdexcept>
#include <string>

namespace turboflutter_py {

namespace py = pybind11;

// A Python callable shared between C++ threads: copies only touch the shared_ptr; the callable is
// released with the GIL held.
inline std::shared_ptr<py::function> share(py::function f) {
    return std::shared_ptr<py::function>(new py::function(std::move(f)), [](py::function* p) {
        py::gil_scoped_acquire gil;
        delete p;
    });
}

// A KeyboardInterrupt raised in a Python callback (Ctrl-C while it ran) interrupts the whole
// computation (core/interrupt.hpp) instead of failing one root: the error stays set for the
// translator of turboflutter::Interrupted (module.cpp).
inline void rethrow_interrupt(py::error_already_set& e) {
    if (!e.matches(PyExc_KeyboardInterrupt)) return;
    turboflutter::request_interrupt();
    throw turboflutter::Interrupted();
}

// "Type: message" of a Python exception on one line, without the traceback that e.what() adds
// (it goes into sweep-point and root messages, which are one line each).
inline std::string error_line(py::error_already_set& e) {
    py::gil_scoped_acquire gil;
    std::string type = "Exception";
    std::string text;
    try {
        type = py::str(e.type().attr("__name__")).cast<std::string>();
        text = py::str(e.value()).cast<std::string>();
    } catch (...) {
        text = e.what();
    }
    std::string out = text.empty() ? type : type + ": " + text;
    for (char& c : out)
        if (c == '\n' || c == '\r') c = ' ';
    return out;
}

// the cascade-solver options of the LINSUB providers (aero None or 'linsub')
inline turboflutter::flutter::LinsubAeroOptions linsub_options(int n_points, const std::string& kernel) {
    turboflutter::flutter::LinsubAeroOptions o;
    o.n_points = n_points;
    o.kernel = kernel;
    return o;
}

inline bool is_linsub(const py::object& aero) {
    return aero.is_none() || (py::isinstance<py::str>(aero) && aero.cast<std::string>() == "linsub");
}

// aero: None -> LINSUB; "linsub" | "theodorsen" | "none"; or callable(strip_index, lambda, sigma_rad)
inline turboflutter::flutter::AeroProvider make_aero(const py::object& aero, int n_points, const std::string& kernel) {
    if (is_linsub(aero)) return turboflutter::flutter::linsub_aero(linsub_options(n_points, kernel));
    if (py::isinstance<py::str>(aero)) {
        const std::string name = aero.cast<std::string>();
        if (name == "theodorsen") return turboflutter::flutter::theodorsen_aero();
        if (name == "none") return turboflutter::flutter::no_aero();
        throw turboflutter::InvalidArgument("aero must be None, 'linsub', 'theodorsen', 'none' or a callable, got '" +
                                            name + "'");
    }
    if (!PyCallable_Check(aero.ptr()))
        throw turboflutter::InvalidArgument("aero must be None, 'linsub', 'theodorsen', 'none' or a callable");
    auto fn = share(aero.cast<py::function>());
    return [fn](const turboflutter::flutter::Strip&, int index, double lambda, double sigma) -> Eigen::Matrix2cd {
        py::gil_scoped_acquire gil;
        try {
            py::object r = (*fn)(index, lambda, sigma);
            auto a = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>::ensure(r);
            if (!a || a.ndim() != 2 || a.shape(0) != 2 || a.shape(1) != 2)
                throw std::runtime_error("aero callable must return a (2, 2) complex array");
            Eigen::Matrix2cd m;
            m << a.at(0, 0), a.at(0, 1), a.at(1, 0), a.at(1, 1);
            return m;
        } catch (py::error_already_set& e) {
            rethrow_interrupt(e);
            throw std::runtime_error(std::string("aero callable raised: ") + error_line(e));
        }
    };
}

// PkOptions::start_aero for the same argument: the coarse LINSUB companion for None / 'linsub'
// (as pk's own default in C++), else none (the main provider throughout)
inline turboflutter::flutter::AeroProvider make_start_aero(const py::object& aero, int n_points,
                                                           const std::string& kernel) {
    if (is_linsub(aero)) return turboflutter::flutter::linsub_start_aero(linsub_options(n_points, kernel));
    return turboflutter::flutter::AeroProvider();
}

}  // namespace turboflutter_py
