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
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(SUMO REQUIRED HINTS /usr/share/sumo/cmake)
# `drive`'s window and input devices (src/drive/, docs/drive.md): Debian's libsdl2-dev ships
# sdl2-config.cmake with the imported target SDL2::SDL2.
find_package(SDL2 2.24 REQUIRED CONFIG)  # SDL_JoystickAttachVirtualEx
# Does teleop/ipopt_abi.h match the linked libipopt? Decides the NMPC's KKT path (docs/nmpc.md).
include(cmake/IpoptAbiProbe.cmake)

# Common warning set for every project target (libraries, the CLI, tests, benches, fuzzers).
# TELEOPSIM_WERROR (ON in the `ci` preset) turns every warning into an error.
option(TELEOPSIM_WERROR "Treat warnings as errors in the project's own targets" OFF)
add_library(teleopsim_warnings INTERFACE)
target_compile_options(teleopsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
if(TELEOPSIM_WERROR)
  target_compile_options(teleopsim_warnings INTERFACE -Werror)
endif()

# teleopsim_library(NAME SOURCES a.cc b.cc ... [DEPS dep ...]): a static library from the
# listed sources (relative to the calling directory), include root = repo. The list is
# explicit so a library that loses its sources fails the configure instead of vanishing.
function(teleopsim_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "teleopsim_library(${name}): unexpected arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "teleopsim_library(${name}): no SOURCES")
  endif()
  add_library(${name} STATIC ${arg_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${arg_DEPS} PRIVATE teleopsim_warnings)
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
