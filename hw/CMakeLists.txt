# The PCI-8136 hardware target (issue 6).
#   armbench_pci8136_api        the vendor C API header (include/pci8136.h), interface only
#   armbench_virtual_card_core  the virtual card's behaviour (VirtualCard), robot-agnostic: unit-tested
#   armbench_virtual_pci8136    the vendor C API implemented by the virtual card on the Bullet plant
#   armbench_rt_core            config, supervisor, timing statistics, real-time setup (no card calls)
#   armbench_rt_card            hardware seam, signal handlers and emergency 0 V, loop, read-back
#                               check, self-test, --zero-outputs, case run (calls the C API), and
#                               --telemetry (the loop's ring, drained into armbench_telemetry)
#   armbench-rt                 the program; links the vendor library when ARMBENCH_PCI8136_LIB is
#                               set, else armbench_virtual_pci8136 (chosen at link time only; each
#                               brings its pci8136_backend() name, which --version prints)
find_package(CLI11 REQUIRED)

add_library(armbench_pci8136_api INTERFACE)
target_include_directories(armbench_pci8136_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(armbench_virtual_card_core STATIC
  virtual_pci8136/virtual_card.cpp
  virtual_pci8136/virtual_card_config.cpp
  virtual_pci8136/output_registers.cpp)
target_include_directories(armbench_virtual_card_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armbench_virtual_card_core
  PUBLIC armbench_pci8136_api armbench_common
  PRIVATE armbench_yaml armbench_warnings)
file(RELATIVE_PATH _armbench_bin_to_data ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/armbench)
target_compile_definitions(armbench_virtual_card_core PRIVATE
  ARMBENCH_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/armbench"
  ARMBENCH_BINDIR_TO_DATADIR="${_armbench_bin_to_data}")

# ARMBENCH_RT_BACKEND: what the package description says about the card library linked.
if(ARMBENCH_PCI8136_LIB)
  add_library(armbench_pci8136_vendor_lib UNKNOWN IMPORTED)
  set_target_properties(armbench_pci8136_vendor_lib PROPERTIES IMPORTED_LOCATION "${ARMBENCH_PCI8136_LIB}")
  get_filename_component(_armbench_vendor_name "${ARMBENCH_PCI8136_LIB}" NAME)
  # The vendor library cannot name itself: this object does (pci8136_backend.hpp).
  add_library(armbench_pci8136_vendor_name STATIC src/vendor_backend.cpp)
  target_compile_definitions(armbench_pci8136_vendor_name PRIVATE ARMBENCH_PCI8136_LIB_NAME="${_armbench_vendor_name}")
  target_link_libraries(armbench_pci8136_vendor_name PUBLIC armbench_pci8136_api PRIVATE armbench_warnings)
  add_library(armbench_pci8136 INTERFACE)
  target_link_libraries(armbench_pci8136 INTERFACE armbench_pci8136_vendor_lib armbench_pci8136_vendor_name)
  set(ARMBENCH_RT_BACKEND "the vendor PCI-8136 library (${_armbench_vendor_name})")
  message(STATUS "hw: armbench-rt links the vendor PCI-8136 library ${ARMBENCH_PCI8136_LIB}")
endif()

add_library(armbench_virtual_pci8136 STATIC
  virtual_pci8136/plant_robot.cpp
  virtual_pci8136/pci8136_c_api.cpp
  virtual_pci8136/backend.cpp)
target_link_libraries(armbench_virtual_pci8136
  PUBLIC armbench_virtual_card_core
  PRIVATE armbench_plant armbench_warnings)
if(NOT ARMBENCH_PCI8136_LIB)
  add_library(armbench_pci8136 INTERFACE)
  target_link_libraries(armbench_pci8136 INTERFACE armbench_virtual_pci8136)
  set(ARMBENCH_RT_BACKEND "the virtual PCI-8136 (a simulated robot; no real card is driven)")
  message(STATUS "hw: armbench-rt links the virtual PCI-8136 (set ARMBENCH_PCI8136_LIB for the vendor library)")
endif()

add_library(armbench_rt_core STATIC
  src/hw_config.cpp
  src/supervisor.cpp
  src/timing_stats.cpp
  src/realtime.cpp)
target_include_directories(armbench_rt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(armbench_rt_core
  PUBLIC armbench_pci8136_api armbench_common armbench_yaml
  PRIVATE armbench_model armbench_results_format armbench_warnings)

# The sanitize preset (ARMBENCH_FAST_TESTS_ONLY) tests the hardware layer's units only (tests/hw:
# test_hw_units; the rt.yaml fuzz target): no card library, no armbench-rt, no package.
if(ARMBENCH_FAST_TESTS_ONLY)
  set_target_properties(armbench_virtual_pci8136 PROPERTIES EXCLUDE_FROM_ALL TRUE)
  return()
endif()

add_library(armbench_rt_card STATIC
  src/pci8136_hardware.cpp
  src/emergency_stop.cpp
  src/signals.cpp
  src/card_open.cpp
  src/output_check.cpp
  src/rt_loop.cpp
  src/self_test.cpp
  src/zero_outputs.cpp
  src/rt_run.cpp
  src/rt_telemetry.cpp
  src/sample_publisher.cpp
  src/rt_overrides.cpp
  src/next_run.cpp)
target_link_libraries(armbench_rt_card
  PUBLIC armbench_rt_core armbench_case armbench_control armbench_telemetry
  PRIVATE armbench_warnings)

add_executable(armbench-rt src/main.cpp)
target_link_libraries(armbench-rt PRIVATE armbench_rt_card armbench_pci8136 CLI11::CLI11 armbench_warnings)
target_compile_definitions(armbench-rt PRIVATE
  ARMBENCH_RT_DEFAULT_CONFIG="${CMAKE_INSTALL_FULL_SYSCONFDIR}/armbench/rt.yaml"
  ARMBENCH_VERSION="${PROJECT_VERSION}")
set_target_properties(armbench-rt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

include(${CMAKE_CURRENT_SOURCE_DIR}/packaging.cmake)
