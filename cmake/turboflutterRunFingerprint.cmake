# ctest script: run cascade_fingerprint and compare its solution hash with the recorded digest.
#   -DTF_FINGERPRINT=<exe> -DTF_DIGEST=<tests/data/cascade_fingerprint.txt> -DTF_WORK_DIR=<dir>
#   -DTF_TOOLCHAIN="<compiler id> <version>|<processor>|<build type>"
# Prints "fingerprint skipped" (ctest SKIP_REGULAR_EXPRESSION) when the toolchain is not the one the
# digest was recorded with (bit-identity is a property of one compiler, libm and flag set).
file(STRINGS "${TF_DIGEST}" _lines REGEX "^[a-z_]+ ")
foreach(_l IN LISTS _lines)
    string(REGEX MATCH "^([a-z_]+) (.*)$" _m "${_l}")
    set(_d_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
endforeach()
set(_recorded "${_d_compiler}|${_d_processor}|${_d_build_type}")
if(NOT _recorded STREQUAL TF_TOOLCHAIN)
    message("fingerprint skipped: digest recorded with ${_recorded}, this build is ${TF_TOOLCHAIN}")
    return()
endif()
file(MAKE_DIRECTORY "${TF_WORK_DIR}")
if(NOT DEFINED _d_skip)
    set(_d_skip "")
endif()
execute_process(COMMAND "${TF_FINGERPRINT}" "${TF_WORK_DIR}/cascade_fingerprint.bin" ${_d_cases} ${_d_sweeps} "${_d_skip}"
    OUTPUT_VARIABLE _out RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cascade_fingerprint failed (${_rc}): ${_out}")
endif()
string(REGEX MATCH "solution ([0-9a-f]+)" _m "${_out}")
if(NOT CMAKE_MATCH_1 STREQUAL _d_solution)
    message(FATAL_ERROR "cascade results differ from the recorded pre-split solver: solution ${CMAKE_MATCH_1}, "
                        "expected ${_d_solution} (${_out})")
endif()
message("cascade results bit-identical to the recorded digest: ${_out}")
