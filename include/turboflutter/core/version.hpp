#pragma once
/// \file version.hpp
/// Library version (from the top-level VERSION file, via CMake) and build configuration.

#include <string>

namespace turboflutter {

/// Version of the compiled library, "MAJOR.MINOR.PATCH".
std::string version();

/// True when the library was built with SuiteSparse (UMFPACK: the forced module's sparse solves).
bool have_suitesparse();

}  // namespace turboflutter
