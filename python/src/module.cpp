// turboflutter._core: the compiled extension.  One submodule _core.<module> per library module,
// filled by `void bind_<module>(pybind11::module_& m)` (global namespace) in
// python/src/bind_<module>.cpp.
//
// Adding a module: add python/src/bind_<module>.cpp.  CMake lists every bind file in the generated
// turboflutter_bind_modules.inc, one line `TURBOFLUTTER_SUBMODULE(<module>)` each, which is all
// that registers it here (set the submodule's docstring in bind_<module> with m.doc() = "...").
#include <pybind11/pybind11.h>

#include <turboflutter/core/error.hpp>
#include <turboflutter/core/interrupt.hpp>
#include <turboflutter/core/version.hpp>

#include <exception>
#include <string>

namespace turboflutter_py {
// "stagger" -> "stagger<suffix>", "strips[2].stagger" -> "strips[2].stagger<suffix>", "ibpa[3]" -> "ibpa<suffix>[3]"
std::string unit_name(const std::string& name, const char* suffix) {
    if (name.empty()) return name;
    const std::size_t dot = name.rfind('.');
    std::size_t end = name.find('[', dot == std::string::npos ? 0 : dot);
    if (end == std::string::npos) end = name.size();
    return name.substr(0, end) + suffix + name.substr(end);
}
}  // namespace turboflutter_py

namespace py = pybind11;

namespace {

// The interrupt hook (core/interrupt.hpp): runs the Python signal handlers on the thread that
// called into the library; a KeyboardInterrupt (or another exception of a handler) stays set
// for the translator below.
bool python_interrupt_hook() {
    if (!Py_IsInitialized()) return false;
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
}

}  // namespace

// Declarations of the bind functions.
#define TURBOFLUTTER_SUBMODULE(name) void bind_##name(py::module_& m);
#include "turboflutter_bind_modules.inc"
#undef TURBOFLUTTER_SUBMODULE

PYBIND11_MODULE(_core, m) {
    m.doc() = "turboflutter compiled core (use the pure-Python API in turboflutter.*)";
    m.attr("__version__") = turboflutter::version();
    m.def("have_suitesparse", &turboflutter::have_suitesparse,
          "True when the library was built with SuiteSparse (UMFPACK: sparse forced-response solves).");

    // turboflutter::InvalidArgument -> turboflutter._core.InvalidArgument (a ValueError) with the
    // attributes parameter, requirement, value; an angle (ArgumentUnit::Angle: value in radians,
    // requirement in degrees) is restated in the Python API's units: "<name>_deg must be
    // <requirement>, got <value in degrees>".
    // (never destroyed: a static py::object would be released after the interpreter's finalisation)
    static auto* invalid = new py::exception<turboflutter::InvalidArgument>(m, "InvalidArgument", PyExc_ValueError);
    m.attr("InvalidArgument").attr("__doc__") =
        "Invalid argument (a ValueError): .parameter names it, .requirement and .value (in the Python API's "
        "units) restate the rule when known.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const turboflutter::InvalidArgument& e) {
            std::string name = e.parameter(), message = e.what();
            double value = e.value();
            if (e.unit() != turboflutter::ArgumentUnit::None) {
                const bool angle = e.unit() == turboflutter::ArgumentUnit::Angle;
                name = turboflutter_py::unit_name(name, angle ? "_deg" : "_hz");
                value *= angle ? 57.29577951308232 : 1.0 / 6.283185307179586;
                message = e.prefix() + name + " must be " + e.requirement() + ", got " +
                          turboflutter::detail::to_string_prec(value) + e.suffix();
            }
            py::object exc = py::handle(invalid->ptr())(message);  // an instance of the exception type
            exc.attr("parameter") = name;
            exc.attr("requirement") = e.requirement();
            exc.attr("value") = e.structured() ? py::cast(value) : py::none();
            PyErr_SetObject(invalid->ptr(), exc.ptr());
        } catch (const turboflutter::Interrupted&) {
            // the workers have joined: later calls start afresh; the handler's exception (set by
            // the hook) is kept, else KeyboardInterrupt
            turboflutter::clear_interrupt();
            if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
        }
    });
    turboflutter::set_interrupt_hook(&python_interrupt_hook);

    py::list modules;
    // One submodule per bind file: _core.<name>, filled by bind_<name>.
#define TURBOFLUTTER_SUBMODULE(name)                  \
    {                                                 \
        py::module_ sub = m.def_submodule(#name);     \
        bind_##name(sub);                             \
        modules.append(#name);                        \
    }
#include "turboflutter_bind_modules.inc"
#undef TURBOFLUTTER_SUBMODULE
    m.attr("__modules__") = modules;
}
