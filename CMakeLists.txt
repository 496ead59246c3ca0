cmake_minimum_required(VERSION 3.18)

# ---------------------------------------------------------------------------
# Version: the single source is the top-level VERSION file (pyproject.toml reads it too).
# ---------------------------------------------------------------------------
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" _tf_version_line LIMIT_COUNT 1)
string(STRIP "${_tf_version_line}" _tf_version_line)
if(NOT _tf_version_line MATCHES "^([0-9]+)\\.([0-9]+)\\.([0-9]+)")
    message(FATAL_ERROR "VERSION must start with MAJOR.MINOR.PATCH, got '${_tf_version_line}'")
endif()
set(_tf_version "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}")

project(turboflutter
    VERSION ${_tf_version}
    DESCRIPTION "Linearized flutter analysis of turbomachine blade rows"
    HOMEPAGE_URL "https://github.com/turboflutter/turboflutter"
    LANGUAGES CXX)

set(TURBOFLUTTER_IS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
    set(TURBOFLUTTER_IS_TOP_LEVEL ON)
endif()

option(TURBOFLUTTER_BUILD_TESTS "Build the C++ tests (Catch2 v2) and register them with ctest" ${TURBOFLUTTER_IS_TOP_LEVEL})
option(TURBOFLUTTER_BUILD_PYTHON "Build the Python extension turboflutter._core (pybind11)" OFF)
option(TURBOFLUTTER_BUILD_EXAMPLES "Build examples/cpp/*.cpp (and run them as ctest smoke tests)" OFF)
option(TURBOFLUTTER_BUILD_BENCHMARKS "Build benchmarks/*.cpp" OFF)
option(TURBOFLUTTER_WITH_SUITESPARSE "Use SuiteSparse (UMFPACK: the forced module's sparse solves) when it is found; without it the forced module solves dense and refuses solver = sparse" ON)
option(TURBOFLUTTER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors in turboflutter's own targets" OFF)
# Developer aid: build only some modules (src/<module>/, tests/cpp/<module>/, python/src/bind_<module>.cpp),
# e.g. -DTURBOFLUTTER_MODULES="core;cascade".  Empty (the default): every module.  core is always built.
set(TURBOFLUTTER_MODULES "" CACHE STRING "Modules to build (semicolon-separated); empty: all")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

# ---------------------------------------------------------------------------
# Build type and flags: Release (-O2) unless the user chose otherwise.
# ---------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo, MinSizeRel)" FORCE)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
    set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags used by the CXX compiler during RELEASE builds." FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The Python module links the static library: everything is position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---------------------------------------------------------------------------
# Dependencies (all from the system; no downloads).
# ---------------------------------------------------------------------------
find_package(Eigen3 3.4 CONFIG REQUIRED)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

set(TURBOFLUTTER_HAVE_SUITESPARSE OFF)
if(TURBOFLUTTER_WITH_SUITESPARSE)
    include(turboflutterSuiteSparse)
    if(TURBOFLUTTER_SUITESPARSE_FOUND)
        set(TURBOFLUTTER_HAVE_SUITESPARSE ON)
    endif()
endif()
message(STATUS "turboflutter ${PROJECT_VERSION}: SuiteSparse ${TURBOFLUTTER_HAVE_SUITESPARSE}")
if(NOT TURBOFLUTTER_HAVE_SUITESPARSE)
    message(STATUS "turboflutter: forced response without SuiteSparse: mistuned systems are solved dense "
                   "(solver 'auto'); solver 'sparse' is refused with an error")
endif()

# LAPACK (zgeev) for the dense complex eigenproblems of mistuned rotors; Eigen's solver otherwise.
option(TURBOFLUTTER_WITH_LAPACK "Use LAPACK for dense complex eigenproblems when it is found" ON)
set(TURBOFLUTTER_HAVE_LAPACK OFF)
if(TURBOFLUTTER_WITH_LAPACK)
    find_package(LAPACK QUIET)
    if(LAPACK_FOUND AND TARGET LAPACK::LAPACK)
        set(TURBOFLUTTER_HAVE_LAPACK ON)
    endif()
endif()
message(STATUS "turboflutter ${PROJECT_VERSION}: LAPACK ${TURBOFLUTTER_HAVE_LAPACK}")

# Warnings for turboflutter's own targets (never exported).
function(turboflutter_target_warnings target)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
        if(TURBOFLUTTER_WARNINGS_AS_ERRORS)
            target_compile_options(${target} PRIVATE -Werror)
        endif()
    endif()
endfunction()

# True when <module> is selected by TURBOFLUTTER_MODULES.
function(turboflutter_module_selected module out)
    if(NOT TURBOFLUTTER_MODULES OR module STREQUAL "core" OR module IN_LIST TURBOFLUTTER_MODULES)
        set(${out} ON PARENT_SCOPE)
    else()
        set(${out} OFF PARENT_SCOPE)
    endif()
endfunction()

# ---------------------------------------------------------------------------
# The library: every src/<module>/*.cpp, one target turboflutter::turboflutter.
# ---------------------------------------------------------------------------
file(GLOB _tf_all_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*/*.cpp")
list(SORT _tf_all_sources)
set(TURBOFLUTTER_SOURCES "")
foreach(_src IN LISTS _tf_all_sources)
    get_filename_component(_dir "${_src}" DIRECTORY)
    get_filename_component(_module "${_dir}" NAME)
    turboflutter_module_selected(${_module} _selected)
    if(_selected)
        list(APPEND TURBOFLUTTER_SOURCES "${_src}")
    endif()
endforeach()
# With TURBOFLUTTER_MODULES set, an example or benchmark that includes a header of a module left out
# (or the all-modules header turboflutter.hpp) is not built.
function(turboflutter_source_skipped file out)
    set(${out} OFF PARENT_SCOPE)
    if(NOT TURBOFLUTTER_MODULES)
        return()
    endif()
    file(STRINGS "${file}" _incs REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]turboflutter/")
    foreach(_inc IN LISTS _incs)
        if(_inc MATCHES "turboflutter/turboflutter\\.hpp")
            set(_module "*all*")
        elseif(_inc MATCHES "turboflutter/([A-Za-z0-9_]+)[/.]")
            set(_module "${CMAKE_MATCH_1}")
        else()
            continue()
        endif()
        turboflutter_module_selected("${_module}" _selected)
        if(NOT _selected)
            message(STATUS "skipping ${file}: module ${_module} not in TURBOFLUTTER_MODULES")
            set(${out} ON PARENT_SCOPE)
            return()
        endif()
    endforeach()
endfunction()

if(TURBOFLUTTER_MODULES)
    message(STATUS "turboflutter: building only the modules core;${TURBOFLUTTER_MODULES}")
endif()
file(GLOB_RECURSE TURBOFLUTTER_HEADERS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/turboflutter/*.hpp")

add_library(turboflutter ${TURBOFLUTTER_SOURCES} ${TURBOFLUTTER_HEADERS})
add_library(turboflutter::turboflutter ALIAS turboflutter)
target_compile_features(turboflutter PUBLIC cxx_std_17)
target_include_directories(turboflutter PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Private headers (src/<module>/*.hpp, never installed) are included as "<module>/<name>.hpp".
target_include_directories(turboflutter PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_compile_definitions(turboflutter PRIVATE TURBOFLUTTER_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(turboflutter PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)
if(TURBOFLUTTER_HAVE_LAPACK)
    target_compile_definitions(turboflutter PRIVATE TURBOFLUTTER_HAVE_LAPACK=1)
    target_link_libraries(turboflutter PRIVATE LAPACK::LAPACK)
endif()
if(TURBOFLUTTER_HAVE_SUITESPARSE)
    # PRIVATE: only src/forced (sparse_solve.cpp) and have_suitesparse() look at it; the headers
    # installed never include SuiteSparse.
    target_compile_definitions(turboflutter PRIVATE TURBOFLUTTER_HAVE_SUITESPARSE=1)
    target_link_libraries(turboflutter PRIVATE SuiteSparse::UMFPACK)
endif()
set_target_properties(turboflutter PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}
    EXPORT_NAME turboflutter)
turboflutter_target_warnings(turboflutter)
# Complex products without the C99 Annex G NaN/inf recovery path (every input is validated
# finite); divisions keep their range scaling.  About 15 % off a cascade solve.  The library's
# own sources are built with -O3 in Release (loop vectorisation of the kernel evaluation).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(turboflutter PRIVATE -fcx-fortran-rules $<$<CONFIG:Release>:-O3>)
endif()

# ---------------------------------------------------------------------------
# Install and export: cmake --install, then find_package(turboflutter CONFIG).
# ---------------------------------------------------------------------------
set(TURBOFLUTTER_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/turboflutter")
install(TARGETS turboflutter EXPORT turboflutterTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/turboflutter"
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development
    FILES_MATCHING PATTERN "*.hpp")
install(EXPORT turboflutterTargets
    NAMESPACE turboflutter::
    DESTINATION ${TURBOFLUTTER_INSTALL_CMAKEDIR} COMPONENT development)
configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/turboflutterConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/turboflutterConfig.cmake"
    INSTALL_DESTINATION ${TURBOFLUTTER_INSTALL_CMAKEDIR})
write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/turboflutterConfigVersion.cmake"
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMinorVersion)
install(FILES
    "${PROJECT_BINARY_DIR}/turboflutterConfig.cmake"
    "${PROJECT_BINARY_DIR}/turboflutterConfigVersion.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/turboflutterSuiteSparse.cmake"
    DESTINATION ${TURBOFLUTTER_INSTALL_CMAKEDIR} COMPONENT development)

# ---------------------------------------------------------------------------
# Tests, examples, benchmarks, Python.
# ---------------------------------------------------------------------------
if(TURBOFLUTTER_BUILD_TESTS OR TURBOFLUTTER_BUILD_EXAMPLES)
    enable_testing()
endif()
if(TURBOFLUTTER_BUILD_TESTS)
    include(turboflutterTests)
endif()
if(TURBOFLUTTER_BUILD_EXAMPLES)
    file(GLOB _tf_examples CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/cpp/*.cpp")
    foreach(_src IN LISTS _tf_examples)
        get_filename_component(_name "${_src}" NAME_WE)
        turboflutter_source_skipped("${_src}" _skip)
        if(_skip)
            continue()
        endif()
        add_executable(example_${_name} "${_src}")
        target_link_libraries(example_${_name} PRIVATE turboflutter::turboflutter)
        turboflutter_target_warnings(example_${_name})
        add_test(NAME example_${_name} COMMAND example_${_name})
        set_tests_properties(example_${_name} PROPERTIES LABELS "example" TIMEOUT 300)
    endforeach()
endif()
if(TURBOFLUTTER_BUILD_BENCHMARKS)
    file(GLOB _tf_benchmarks CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/benchmarks/*.cpp")
    foreach(_src IN LISTS _tf_benchmarks)
        get_filename_component(_name "${_src}" NAME_WE)
        turboflutter_source_skipped("${_src}" _skip)
        if(_skip)
            continue()
        endif()
        add_executable(${_name} "${_src}")
        target_link_libraries(${_name} PRIVATE turboflutter::turboflutter Threads::Threads)
        turboflutter_target_warnings(${_name})
    endforeach()
    if(TURBOFLUTTER_BUILD_TESTS AND TARGET cascade_fingerprint)
        # cascade results bit-identical to the recorded solver output (tests/data/README.md)
        add_test(NAME cascade_fingerprint
            COMMAND ${CMAKE_COMMAND}
                -DTF_FINGERPRINT=$<TARGET_FILE:cascade_fingerprint>
                -DTF_DIGEST=${PROJECT_SOURCE_DIR}/tests/data/cascade_fingerprint.txt
                -DTF_WORK_DIR=${PROJECT_BINARY_DIR}/cascade_fingerprint_test
                "-DTF_TOOLCHAIN=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}|${CMAKE_SYSTEM_PROCESSOR}|$<CONFIG>"
                -P ${PROJECT_SOURCE_DIR}/cmake/turboflutterRunFingerprint.cmake)
        set_tests_properties(cascade_fingerprint PROPERTIES LABELS "cpp;cascade" TIMEOUT 300
            SKIP_REGULAR_EXPRESSION "fingerprint skipped")
    endif()
endif()
if(TURBOFLUTTER_BUILD_PYTHON)
    include(turboflutterPython)
endif()
