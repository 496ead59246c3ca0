# C++ tests: one executable per tests/cpp/<module>/ directory, built from its *.test.cpp and the
# shared Catch2 v2 main (tests/cpp/main.cpp), registered with ctest as cpp_<module>.
# Plus the install/find_package consumer test (tests/cmake_consumer/).

# Catch2 v2 (Debian: catch2, header catch2/catch.hpp).  Prefer its CMake config, else the header.
find_package(Catch2 2 CONFIG QUIET)
if(NOT TARGET Catch2::Catch2)
    find_path(TURBOFLUTTER_CATCH2_INCLUDE_DIR catch2/catch.hpp)
    if(NOT TURBOFLUTTER_CATCH2_INCLUDE_DIR)
        message(FATAL_ERROR "Catch2 v2 not found (Debian: apt-get install catch2); "
                            "or configure with -DTURBOFLUTTER_BUILD_TESTS=OFF")
    endif()
    add_library(Catch2::Catch2 INTERFACE IMPORTED)
    set_target_properties(Catch2::Catch2 PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${TURBOFLUTTER_CATCH2_INCLUDE_DIR}")
endif()

# Reference data of the tests (tests/data/, its sources in tests/data/README.md).
set(TURBOFLUTTER_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data")

add_library(turboflutter_catch_main OBJECT "${PROJECT_SOURCE_DIR}/tests/cpp/main.cpp")
target_link_libraries(turboflutter_catch_main PRIVATE Catch2::Catch2)

file(GLOB _tf_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/cpp/*")
list(SORT _tf_test_dirs)
foreach(_dir IN LISTS _tf_test_dirs)
    if(NOT IS_DIRECTORY "${_dir}")
        continue()
    endif()
    get_filename_component(_module "${_dir}" NAME)
    turboflutter_module_selected(${_module} _selected)
    if(NOT _selected)
        continue()
    endif()
    file(GLOB _tf_test_sources CONFIGURE_DEPENDS "${_dir}/*.test.cpp")
    if(NOT _tf_test_sources)
        continue()
    endif()
    list(SORT _tf_test_sources)
    add_executable(test_${_module} ${_tf_test_sources} $<TARGET_OBJECTS:turboflutter_catch_main>)
    target_link_libraries(test_${_module} PRIVATE turboflutter::turboflutter Catch2::Catch2 Threads::Threads)
    # the kernel unit tests (cascade) exercise private headers of src/<module>/
    target_include_directories(test_${_module} PRIVATE "${PROJECT_SOURCE_DIR}/src")
    target_compile_definitions(test_${_module} PRIVATE
        TURBOFLUTTER_TEST_DATA_DIR="${TURBOFLUTTER_TEST_DATA_DIR}"
        TURBOFLUTTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    turboflutter_target_warnings(test_${_module})
    add_test(NAME cpp_${_module} COMMAND test_${_module})
    set_tests_properties(cpp_${_module} PROPERTIES LABELS "cpp;${_module}" TIMEOUT 1500)
endforeach()

# Install into a temporary prefix, then build and run tests/cmake_consumer against it.
add_test(NAME cmake_consumer
    COMMAND ${CMAKE_COMMAND}
        -DTF_BINARY_DIR=${PROJECT_BINARY_DIR}
        -DTF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DTF_WORK_DIR=${PROJECT_BINARY_DIR}/cmake_consumer_test
        -DTF_CONFIG=$<CONFIG>
        -DTF_GENERATOR=${CMAKE_GENERATOR}
        -DTF_CXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DTF_EXPECTED_VERSION=${PROJECT_VERSION}
        -P ${PROJECT_SOURCE_DIR}/cmake/turboflutterRunConsumer.cmake)
set_tests_properties(cmake_consumer PROPERTIES LABELS "packaging" TIMEOUT 900)
