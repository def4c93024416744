# IpoptAbiProbe: proves teleop/ipopt_abi.h against the libipopt this build links, at
# configure time. docs/nmpc.md, "How the shim is proved at configure time", describes it.
#
# teleop/ipopt_abi.h declares Ipopt internals that Debian ships no headers for, so a layout
# mismatch would not fail the build: it would corrupt memory at run time. This module
# compiles cmake/ipopt_abi_probe.cc (which includes teleop/ipopt_abi.h itself) with
# TELEOPSIM_IPOPT_ABI=1, runs it in a child process with a timeout, and reads its last line.
# The probe solves two small NLPs through a custom AugSystemSolver (linear_solver custom,
# AlgorithmBuilder, OptimizeNLP / ReOptimizeNLP) and through MUMPS and exits 0 only if both
# take the same iterations to the same solution. A compile error, a crash, a timeout or a
# difference leaves the Riccati KKT path out of the build.
#
# Needs: the imported targets PkgConfig::IPOPT and Eigen3::Eigen, IPOPT_VERSION and
# IPOPT_LINK_LIBRARIES (pkg_check_modules).
# Sets (cache, INTERNAL):
#   TELEOPSIM_IPOPT_ABI          1 if the probe passed, else 0 (compile definition, teleop)
#   TELEOPSIM_IPOPT_ABI_SUMMARY  the probe's result line: "passed: ..." or "failed: ..."
#   TELEOPSIM_IPOPT_ABI_PROBE_KEY  what the result was computed from (see below)
# The result is reused while the key is unchanged: Ipopt's version, the SHA-256 of the
# linked libipopt, of the probe, of teleop/ipopt_abi.h and of this file, the compiler and its
# flags. Editing any of those files re-runs the configure (CMAKE_CONFIGURE_DEPENDS) and
# with it the probe. `cmake -U TELEOPSIM_IPOPT_ABI_PROBE_KEY` forces a re-run. A timeout is
# not cached.

option(TELEOPSIM_REQUIRE_RICCATI_KKT
       "Fail the configure unless the Ipopt ABI probe passes (the Riccati KKT path is built)" OFF)

# Seconds the probe may run (it takes ~0.3 s; a wrong vtable slot could also loop).
set(_teleopsim_probe_timeout 120)
set(_teleopsim_probe_source ${CMAKE_CURRENT_LIST_DIR}/ipopt_abi_probe.cc)
set(_teleopsim_probe_dir ${CMAKE_BINARY_DIR}/ipopt_abi_probe)

# The libipopt that the teleop target links (full path from pkg-config, symlinks resolved).
set(_teleopsim_libipopt "")
foreach(_lib IN LISTS IPOPT_LINK_LIBRARIES)
  if(_lib MATCHES "/libipopt[^/]*$")
    file(REAL_PATH "${_lib}" _teleopsim_libipopt)
    break()
  endif()
endforeach()

set(_teleopsim_probe_inputs ${_teleopsim_probe_source} ${PROJECT_SOURCE_DIR}/teleop/ipopt_abi.h
                            ${CMAKE_CURRENT_LIST_FILE})
if(_teleopsim_libipopt)
  list(APPEND _teleopsim_probe_inputs ${_teleopsim_libipopt})
endif()
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${_teleopsim_probe_inputs})

set(_teleopsim_probe_key "ipopt ${IPOPT_VERSION};${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION};${CMAKE_CXX_FLAGS}")
foreach(_f IN LISTS _teleopsim_probe_inputs)
  file(SHA256 ${_f} _h)
  string(APPEND _teleopsim_probe_key ";${_f} ${_h}")
endforeach()
string(SHA256 _teleopsim_probe_key "${_teleopsim_probe_key}")

if(DEFINED TELEOPSIM_IPOPT_ABI_PROBE_KEY AND TELEOPSIM_IPOPT_ABI_PROBE_KEY STREQUAL _teleopsim_probe_key)
  set(_teleopsim_probe_how "cached")
else()
  set(_teleopsim_probe_how "run")
  set(_teleopsim_probe_cache ON)
  set(_teleopsim_probe_exe ${_teleopsim_probe_dir}/teleopsim_ipopt_abi_probe)
  file(REMOVE ${_teleopsim_probe_exe})
  if(NOT _teleopsim_libipopt)
    set(_summary "failed: no libipopt among pkg-config's IPOPT_LINK_LIBRARIES")
  else()
    try_compile(_teleopsim_probe_built ${_teleopsim_probe_dir}/build
                SOURCES ${_teleopsim_probe_source}
                CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}"
                COMPILE_DEFINITIONS -DTELEOPSIM_IPOPT_ABI=1
                LINK_LIBRARIES PkgConfig::IPOPT Eigen3::Eigen
                CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
                OUTPUT_VARIABLE _out
                COPY_FILE ${_teleopsim_probe_exe})
    file(WRITE ${_teleopsim_probe_dir}/compile.log "${_out}")
    if(NOT _teleopsim_probe_built)
      set(_summary "failed: the probe did not compile with teleop/ipopt_abi.h (${_teleopsim_probe_dir}/compile.log)")
    else()
      # A child process: a crash or memory corruption ends the probe, not the configure.
      execute_process(COMMAND ${_teleopsim_probe_exe}
                      RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err
                      TIMEOUT ${_teleopsim_probe_timeout})
      file(WRITE ${_teleopsim_probe_dir}/run.log "exit: ${_rc}\n${_out}${_err}")
      string(REGEX MATCH "(passed|failed): [^\n]*\n?$" _summary "${_out}")
      string(STRIP "${_summary}" _summary)
      if(_rc STREQUAL "0" AND _summary MATCHES "^passed: ")
        # passed
      elseif(_rc STREQUAL "1" AND _summary MATCHES "^failed: ")
        # the probe's own reason
      elseif(_rc MATCHES "timeout")
        set(_summary "failed: the probe did not finish within ${_teleopsim_probe_timeout} s")
        set(_teleopsim_probe_cache OFF)
      else()
        set(_summary "failed: the probe ended with '${_rc}' (${_teleopsim_probe_dir}/run.log)")
      endif()
    endif()
  endif()
  if(_summary MATCHES "^passed: ")
    set(TELEOPSIM_IPOPT_ABI 1 CACHE INTERNAL "Ipopt ABI probe passed: the Riccati KKT path is built")
  else()
    set(TELEOPSIM_IPOPT_ABI 0 CACHE INTERNAL "Ipopt ABI probe passed: the Riccati KKT path is built")
  endif()
  set(TELEOPSIM_IPOPT_ABI_SUMMARY "${_summary}" CACHE INTERNAL "Ipopt ABI probe result line")
  if(_teleopsim_probe_cache)
    set(TELEOPSIM_IPOPT_ABI_PROBE_KEY "${_teleopsim_probe_key}" CACHE INTERNAL "Ipopt ABI probe inputs")
  else()
    unset(TELEOPSIM_IPOPT_ABI_PROBE_KEY CACHE)
  endif()
endif()

# "passed: custom KKT: ..." -> "passed (custom KKT: ...)"
string(REGEX REPLACE "^passed: (.*)$" "passed (\\1)" _teleopsim_probe_line "${TELEOPSIM_IPOPT_ABI_SUMMARY}")
if(TELEOPSIM_IPOPT_ABI)
  message(STATUS "teleopsim: Ipopt ABI probe (${_teleopsim_probe_how}): ${_teleopsim_probe_line} -> Riccati KKT path enabled")
else()
  message(STATUS "teleopsim: Ipopt ABI probe (${_teleopsim_probe_how}): ${_teleopsim_probe_line} -> MUMPS only")
  if(TELEOPSIM_REQUIRE_RICCATI_KKT)
    message(FATAL_ERROR "teleopsim: TELEOPSIM_REQUIRE_RICCATI_KKT is ON but the Ipopt ABI probe "
                        "${_teleopsim_probe_line} (the Riccati KKT path cannot be built)")
  endif()
endif()
