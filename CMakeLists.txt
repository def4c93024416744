cmake_minimum_required(VERSION 3.25)
project(teleopsim VERSION 0.1.0 LANGUAGES CXX)

# teleopsim: remote driving under 4G delay, embedded in SUMO traffic.
# Module graph (one direction only): common <- vehicle <- teleop <- src. See docs/architecture.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TELEOPSIM_BUILD_TESTS "Build GoogleTest suites" ON)
option(TELEOPSIM_BUILD_BENCH "Build Google Benchmark targets" ON)
option(TELEOPSIM_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(TELEOPSIM_FUZZ "Build libFuzzer targets (clang only)" OFF)

if(TELEOPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer (tests/fuzz/, tools/fuzz, docs/hardening.md): every library is instrumented for
# coverage (fuzzer-no-link) and built with ASan + UBSan; the fuzz targets add -fsanitize=fuzzer.
if(TELEOPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TELEOPSIM_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(SUMO REQUIRED HINTS /usr/share/sumo/cmake)
# Does teleop/ipopt_abi.h match the linked libipopt? Decides the NMPC's KKT path (docs/nmpc.md).
include(cmake/IpoptAbiProbe.cmake)

# Common warning set for the project's own targets.
add_library(teleopsim_warnings INTERFACE)
target_compile_options(teleopsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# teleopsim_library(NAME DIR DEPS...): a static library from DIR/*.cc, include root = repo.
function(teleopsim_library name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cc)
  if(NOT srcs)
    message(STATUS "teleopsim: ${name} has no sources yet, skipped")
    return()
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN} PRIVATE teleopsim_warnings)
endfunction()

add_subdirectory(common)
add_subdirectory(vehicle)
add_subdirectory(teleop)
add_subdirectory(src)

if(TELEOPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TELEOPSIM_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()
if(TELEOPSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
