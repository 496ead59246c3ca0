# A downstream project: uses an installed turboflutter through find_package only.
cmake_minimum_required(VERSION 3.18)
project(turboflutter_consumer LANGUAGES CXX)

find_package(turboflutter CONFIG REQUIRED)
message(STATUS "found turboflutter ${turboflutter_VERSION} in ${turboflutter_DIR}")

if(DEFINED EXPECTED_TURBOFLUTTER_PREFIX)
    get_filename_component(_dir "${turboflutter_DIR}" REALPATH)
    get_filename_component(_prefix "${EXPECTED_TURBOFLUTTER_PREFIX}" REALPATH)
    string(FIND "${_dir}" "${_prefix}/" _pos)
    if(NOT _pos EQUAL 0)
        message(FATAL_ERROR "turboflutter found in ${_dir}, expected under ${_prefix}")
    endif()
endif()
if(DEFINED EXPECTED_TURBOFLUTTER_VERSION AND NOT turboflutter_VERSION VERSION_EQUAL EXPECTED_TURBOFLUTTER_VERSION)
    message(FATAL_ERROR "turboflutter_VERSION ${turboflutter_VERSION} != ${EXPECTED_TURBOFLUTTER_VERSION}")
endif()

add_executable(turboflutter_consumer main.cpp)
if(DEFINED CONSUMER_ALL_HEADERS_TU)  # a translation unit including every installed header
    target_sources(turboflutter_consumer PRIVATE "${CONSUMER_ALL_HEADERS_TU}")
endif()
target_link_libraries(turboflutter_consumer PRIVATE turboflutter::turboflutter)
target_compile_definitions(turboflutter_consumer PRIVATE
    EXPECTED_VERSION="${turboflutter_VERSION}")
