# ctest driver (cmake -P): install the already built library into a fresh temporary prefix,
# configure and build tests/cmake_consumer against it with find_package(turboflutter CONFIG),
# and run the consumer.  Fails on any error.
foreach(_v TF_BINARY_DIR TF_SOURCE_DIR TF_WORK_DIR TF_GENERATOR TF_EXPECTED_VERSION)
    if(NOT DEFINED ${_v})
        message(FATAL_ERROR "${_v} not set")
    endif()
endforeach()
if(NOT TF_CONFIG)
    set(TF_CONFIG Release)
endif()

set(_prefix "${TF_WORK_DIR}/prefix")
set(_build "${TF_WORK_DIR}/build")
file(REMOVE_RECURSE "${TF_WORK_DIR}")
file(MAKE_DIRECTORY "${TF_WORK_DIR}")

function(_tf_run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0)
        string(REPLACE ";" " " _cmd "${ARGN}")
        message(FATAL_ERROR "command failed (${_rc}): ${_cmd}")
    endif()
endfunction()

message(STATUS "installing turboflutter into ${_prefix}")
_tf_run(${CMAKE_COMMAND} --install "${TF_BINARY_DIR}" --prefix "${_prefix}" --config "${TF_CONFIG}")

set(_cfg "")
file(GLOB_RECURSE _cfg "${_prefix}/*/turboflutterConfig.cmake")
if(NOT _cfg)
    message(FATAL_ERROR "no turboflutterConfig.cmake installed under ${_prefix}")
endif()

# The implementation headers are private (src/<module>/): none may be installed.
file(GLOB_RECURSE _private "${_prefix}/include/turboflutter/*/detail/*")
if(_private)
    message(FATAL_ERROR "private headers installed: ${_private}")
endif()

message(STATUS "configuring tests/cmake_consumer")
set(_cxx "")
if(TF_CXX_COMPILER)
    set(_cxx "-DCMAKE_CXX_COMPILER=${TF_CXX_COMPILER}")
endif()
_tf_run(${CMAKE_COMMAND} -S "${TF_SOURCE_DIR}/tests/cmake_consumer" -B "${_build}" -G "${TF_GENERATOR}"
    ${_cxx} -DCMAKE_BUILD_TYPE=${TF_CONFIG} "-DCMAKE_PREFIX_PATH=${_prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    "-DEXPECTED_TURBOFLUTTER_PREFIX=${_prefix}"
    "-DEXPECTED_TURBOFLUTTER_VERSION=${TF_EXPECTED_VERSION}")
_tf_run(${CMAKE_COMMAND} --build "${_build}" --config "${TF_CONFIG}")

find_program(_consumer NAMES turboflutter_consumer PATHS "${_build}" "${_build}/${TF_CONFIG}" NO_DEFAULT_PATH)
if(NOT _consumer)
    message(FATAL_ERROR "consumer executable not built")
endif()
_tf_run("${_consumer}")
message(STATUS "cmake consumer: OK")
