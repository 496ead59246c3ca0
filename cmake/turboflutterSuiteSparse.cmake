# Locate SuiteSparse's UMFPACK (the sparse LU of the forced module, through Eigen's
# UmfPackSupport) without failing when it is absent.
#
# Defines the imported target SuiteSparse::UMFPACK (the name SuiteSparse >= 7 uses in its own
# CMake config) and sets TURBOFLUTTER_SUITESPARSE_FOUND.  Order: SuiteSparse's CMake config
# (>= 7), then a header/library search (Debian's libsuitesparse-dev 5.x ships no CMake config):
# umfpack.h, libumfpack and the libraries it calls (AMD, SuiteSparse_config).  Used by the build
# (linked PRIVATE, only src/forced includes it) and by the installed turboflutterConfig.cmake
# (a static libturboflutter needs it at the consumer's link).
include_guard(GLOBAL)

set(TURBOFLUTTER_SUITESPARSE_FOUND FALSE)

if(NOT TARGET SuiteSparse::UMFPACK)
    find_package(UMFPACK CONFIG QUIET)
endif()

if(NOT TARGET SuiteSparse::UMFPACK)
    find_path(TURBOFLUTTER_UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
    find_library(TURBOFLUTTER_UMFPACK_LIBRARY umfpack)
    find_library(TURBOFLUTTER_AMD_LIBRARY amd)
    find_library(TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
    mark_as_advanced(TURBOFLUTTER_UMFPACK_INCLUDE_DIR TURBOFLUTTER_UMFPACK_LIBRARY TURBOFLUTTER_AMD_LIBRARY
        TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY)
    if(TURBOFLUTTER_UMFPACK_INCLUDE_DIR AND TURBOFLUTTER_UMFPACK_LIBRARY AND TURBOFLUTTER_AMD_LIBRARY
       AND TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY)
        add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED)
        set_target_properties(SuiteSparse::UMFPACK PROPERTIES
            IMPORTED_LOCATION "${TURBOFLUTTER_UMFPACK_LIBRARY}"
            INTERFACE_INCLUDE_DIRECTORIES "${TURBOFLUTTER_UMFPACK_INCLUDE_DIR}"
            INTERFACE_LINK_LIBRARIES "${TURBOFLUTTER_AMD_LIBRARY};${TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY}")
    endif()
endif()

if(TARGET SuiteSparse::UMFPACK)
    set(TURBOFLUTTER_SUITESPARSE_FOUND TRUE)
endif()
