#include "turboflutter/core/version.hpp"

#ifndef TURBOFLUTTER_VERSION_STRING
#error "TURBOFLUTTER_VERSION_STRING must be defined by the build system"
#endif

namespace turboflutter {

std::string version() { return TURBOFLUTTER_VERSION_STRING; }

bool have_suitesparse() {
#ifdef TURBOFLUTTER_HAVE_SUITESPARSE
    return true;
#else
    return false;
#endif
}

}  // namespace turboflutter
