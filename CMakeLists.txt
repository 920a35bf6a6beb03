cmake_minimum_required(VERSION 3.25)
project(armbench VERSION 0.1.0 LANGUAGES C CXX)

# Layers of src/, each its own library target(s), dependencies pointing one way (the graph is
# drawn in docs/architecture.md). Every layer is always built; the renderer is optional
# (ARMBENCH_BUILD_RENDER, off in the hw preset for the controller PC, which has no OSMesa).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARMBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARMBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ARMBENCH_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(ARMBENCH_BUILD_RENDER "Build the OSMesa renderer (OFF for a build without OSMesa, e.g. on the controller PC)" ON)
option(ARMBENCH_BUILD_HW "Build the hardware target armbench-rt" ON)
option(ARMBENCH_BUILD_PYTHON "Build the Python module armbench (pybind11, python/)" ON)
option(ARMBENCH_BUILD_FUZZ "Link the fuzz targets of tests/fuzz with libFuzzer and instrument every target for it (clang only; the sanitize preset)" OFF)
option(ARMBENCH_FAST_TESTS_ONLY "Build only the test executables of the fast labels, no simulation/regression/hil/package tests (the sanitize preset)" OFF)
set(ARMBENCH_PCI8136_LIB "" CACHE FILEPATH "Vendor PCI-8136 library; empty links the virtual PCI-8136")

add_library(armbench_warnings INTERFACE)
target_compile_options(armbench_warnings INTERFACE -Wall -Wextra -Wpedantic)
# Warnings as errors for the project's own targets (the ones linking armbench_warnings); third-party
# headers come in as system includes and do not count. scripts/test (and so CI) turns it on.
option(ARMBENCH_WERROR "Treat warnings in the project's own code as errors" OFF)
if(ARMBENCH_WERROR)
  target_compile_options(armbench_warnings INTERFACE -Werror)
endif()
if(ARMBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ARMBENCH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ARMBENCH_BUILD_FUZZ needs clang (libFuzzer): cmake --preset sanitize")
  endif()
  # Coverage for libFuzzer in every target; the fuzz targets alone link its main (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
enable_testing()

foreach(layer common control kinematics trajectory model plant experiment export identify sweep render telemetry dashboard app)
  add_subdirectory(src/${layer})
endforeach()

# The installed C++ package (cmake/armbench_package.cmake): libraries, public headers, CMake
# config and pkg-config files, all in the `development` install component.
include(cmake/armbench_package.cmake)

if(ARMBENCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

add_subdirectory(web)  # the dashboard page of `armbench serve`

if(ARMBENCH_BUILD_HW)
  add_subdirectory(hw)
endif()
if(ARMBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ARMBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
