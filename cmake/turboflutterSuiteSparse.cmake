# Locate SuiteSparse's CHOLMOD and SPQR without failing when they are absent.
#
# Defines the imported targets SuiteSparse::CHOLMOD and SuiteSparse::SPQR (the names that
# SuiteSparse >= 7 uses in its own CMake configs) and sets TURBOFLUTTER_SUITESPARSE_FOUND.
# Order: SuiteSparse's CMake configs (>= 7), then a header/library search (Debian's
# libsuitesparse-dev 5.x ships no CMake config).  Used by the build and by the installed
# turboflutterConfig.cmake.
include_guard(GLOBAL)

set(TURBOFLUTTER_SUITESPARSE_FOUND FALSE)

if(NOT TARGET SuiteSparse::CHOLMOD OR NOT TARGET SuiteSparse::SPQR)
    find_package(CHOLMOD CONFIG QUIET)
    find_package(SPQR CONFIG QUIET)
endif()

if(NOT TARGET SuiteSparse::CHOLMOD OR NOT TARGET SuiteSparse::SPQR)
    find_path(TURBOFLUTTER_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
    find_path(TURBOFLUTTER_SPQR_INCLUDE_DIR SuiteSparseQR.hpp PATH_SUFFIXES suitesparse)
    find_library(TURBOFLUTTER_CHOLMOD_LIBRARY cholmod)
    find_library(TURBOFLUTTER_SPQR_LIBRARY spqr)
    find_library(TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
    mark_as_advanced(TURBOFLUTTER_CHOLMOD_INCLUDE_DIR TURBOFLUTTER_SPQR_INCLUDE_DIR
        TURBOFLUTTER_CHOLMOD_LIBRARY TURBOFLUTTER_SPQR_LIBRARY TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY)
    if(TURBOFLUTTER_CHOLMOD_INCLUDE_DIR AND TURBOFLUTTER_SPQR_INCLUDE_DIR AND TURBOFLUTTER_CHOLMOD_LIBRARY
       AND TURBOFLUTTER_SPQR_LIBRARY AND TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY)
        if(NOT TARGET SuiteSparse::CHOLMOD)
            add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
            set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
                IMPORTED_LOCATION "${TURBOFLUTTER_CHOLMOD_LIBRARY}"
                INTERFACE_INCLUDE_DIRECTORIES "${TURBOFLUTTER_CHOLMOD_INCLUDE_DIR}"
                INTERFACE_LINK_LIBRARIES "${TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY}")
        endif()
        if(NOT TARGET SuiteSparse::SPQR)
            add_library(SuiteSparse::SPQR UNKNOWN IMPORTED)
            set_target_properties(SuiteSparse::SPQR PROPERTIES
                IMPORTED_LOCATION "${TURBOFLUTTER_SPQR_LIBRARY}"
                INTERFACE_INCLUDE_DIRECTORIES "${TURBOFLUTTER_SPQR_INCLUDE_DIR}"
                INTERFACE_LINK_LIBRARIES "SuiteSparse::CHOLMOD;${TURBOFLUTTER_SUITESPARSECONFIG_LIBRARY}")
        endif()
    endif()
endif()

if(TARGET SuiteSparse::CHOLMOD AND TARGET SuiteSparse::SPQR)
    set(TURBOFLUTTER_SUITESPARSE_FOUND TRUE)
endif()
