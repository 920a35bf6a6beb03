# Tests of the hardware target (issue 6).
#   test_hw_units   virtual card logic (scripted robot), supervisor, timing statistics, hw config
#   test_hw_trips   armbench-rt processes on the virtual card: each trip, bad input, self-test; every
#                   stop signal, a crash, kill -9 + --zero-outputs, stuck outputs (label hil)
#   test_hw_hil     Case 2 in real time on the virtual card vs the simulator runner (label hil)
#   test_hw_hil_identify  armbench identify fits the card's plant from an armbench-rt run (label hil)
#   hw_package*     cpack -> scripts/flash --root / --ssh (fake host) through dpkg -> the installed binary
#                   passes --self-test; conffile kept; lintian, hardening, unit sandbox, man pages (label package)
set(ARMBENCH_HW_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)

add_executable(test_hw_units test_virtual_card.cpp test_rt_core.cpp)
target_link_libraries(test_hw_units PRIVATE armbench_virtual_card_core armbench_rt_core armbench_plant GTest::gtest_main
                      armbench_warnings)
target_compile_definitions(test_hw_units PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_hw_units DISCOVERY_TIMEOUT 30)

# The rest: labels hil and package (tests/CMakeLists.txt).
if(ARMBENCH_FAST_TESTS_ONLY)
  return()
endif()

# The process tests run armbench-rt against the virtual card: not when it links the vendor library.
if(ARMBENCH_PCI8136_LIB)
  return()
endif()
set(_hw_defs
  ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ARMBENCH_RT_EXE="$<TARGET_FILE:armbench-rt>"
  ARMBENCH_TEST_SCRATCH="${ARMBENCH_HW_SCRATCH}")

add_executable(test_hw_trips test_rt_trips.cpp test_rt_safe_stop.cpp)
# armbench_virtual_card_core: the output-register file reader (the outputs of a process that died).
target_link_libraries(test_hw_trips PRIVATE armbench_virtual_card_core GTest::gtest_main armbench_warnings)
target_compile_definitions(test_hw_trips PRIVATE ${_hw_defs})
add_dependencies(test_hw_trips armbench-rt)
gtest_discover_tests(test_hw_trips DISCOVERY_TIMEOUT 30 PROPERTIES LABELS hil TIMEOUT 60 RUN_SERIAL TRUE)

add_executable(test_hw_hil test_hil_case2.cpp)
target_link_libraries(test_hw_hil PRIVATE armbench_case GTest::gtest_main armbench_warnings)
target_compile_definitions(test_hw_hil PRIVATE ${_hw_defs} ARMBENCH_EXE="$<TARGET_FILE:armbench>")
add_dependencies(test_hw_hil armbench-rt armbench)
# RUN_SERIAL: a real-time run shares the two cores with nothing else of the suite.
gtest_discover_tests(test_hw_hil DISCOVERY_TIMEOUT 30 PROPERTIES LABELS hil TIMEOUT 300 RUN_SERIAL TRUE)
# Identification from a real-time run on the virtual card (armbench-rt's timeseries CSV as the target).
add_executable(test_hw_hil_identify test_hil_identify.cpp)
target_link_libraries(test_hw_hil_identify PRIVATE armbench_model GTest::gtest_main armbench_warnings)
target_compile_definitions(test_hw_hil_identify PRIVATE ${_hw_defs} ARMBENCH_EXE="$<TARGET_FILE:armbench>")
add_dependencies(test_hw_hil_identify armbench-rt armbench)
gtest_discover_tests(test_hw_hil_identify DISCOVERY_TIMEOUT 30 PROPERTIES LABELS hil TIMEOUT 300 RUN_SERIAL TRUE)

# The package (label package): cpack builds it once (fixture hw_deb); then its contents and the
# install by scripts/flash --root through dpkg (a hand-edited conffile kept across a re-flash and an
# upgrade), scripts/flash --ssh against a fake host, lintian, hardening-check, the unit's sandbox,
# the man pages. lintian and hardening-check judge the package build (preset hw: prefix /usr,
# hardened flags) and report "skipped" in other builds.
set(_deb ${ARMBENCH_HW_SCRATCH}/deb)
set(_sh ${CMAKE_CURRENT_SOURCE_DIR})
set(_dirs ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_SYSCONFDIR} ${CMAKE_INSTALL_FULL_DATADIR})
add_test(NAME hw_package_build COMMAND ${_sh}/package_build.sh ${PROJECT_BINARY_DIR} ${CMAKE_CPACK_COMMAND} ${_deb})
set_tests_properties(hw_package_build PROPERTIES FIXTURES_SETUP hw_deb LABELS package TIMEOUT 300)
add_test(NAME hw_package COMMAND ${_sh}/package_test.sh ${PROJECT_SOURCE_DIR} ${_deb} ${ARMBENCH_HW_SCRATCH}/package
                                 ${_dirs})
add_test(NAME hw_package_ssh COMMAND ${_sh}/package_ssh_test.sh ${PROJECT_SOURCE_DIR} ${_deb}
                                     ${ARMBENCH_HW_SCRATCH}/package_ssh ${CMAKE_INSTALL_FULL_BINDIR}
                                     ${CMAKE_INSTALL_FULL_SYSCONFDIR})
set_tests_properties(hw_package hw_package_ssh PROPERTIES FIXTURES_REQUIRED hw_deb LABELS package TIMEOUT 300)
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr" AND CMAKE_CXX_FLAGS MATCHES "-fstack-protector-strong")
  add_test(NAME hw_package_lintian COMMAND ${_sh}/package_lintian_test.sh ${_deb})
  add_test(NAME hw_hardening COMMAND ${_sh}/hardening_test.sh $<TARGET_FILE:armbench-rt>)
else()
  foreach(t hw_package_lintian hw_hardening)
    add_test(NAME ${t} COMMAND sh -c "echo 'skipped: judges the package build (cmake --preset hw: prefix /usr, \
hardened flags); this build: prefix ${CMAKE_INSTALL_PREFIX}'; exit 77")
  endforeach()
endif()
set_tests_properties(hw_package_lintian PROPERTIES FIXTURES_REQUIRED hw_deb)
set_tests_properties(hw_package_lintian hw_hardening PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME hw_unit_security
  COMMAND ${_sh}/unit_security_test.sh ${PROJECT_BINARY_DIR}/hw/armbench-rt.service $<TARGET_FILE:armbench-rt>
          ${PROJECT_SOURCE_DIR} ${ARMBENCH_HW_SCRATCH}/unit_security)
# RUN_SERIAL: it runs the real-time loop briefly.
set_tests_properties(hw_unit_security PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME hw_man_pages COMMAND ${_sh}/man_pages_test.sh $<TARGET_FILE:armbench-rt> $<TARGET_FILE:armbench>
                                   ${PROJECT_SOURCE_DIR}/man)
set_tests_properties(hw_man_pages PROPERTIES LABELS package TIMEOUT 60)
