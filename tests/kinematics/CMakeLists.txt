# Kinematics tests: FK anchors, Jacobian vs finite differences, IK round trips and the paper's
# Case 2 / Case 3 targets, unreachable targets; agreement with the URDF; the fk/ik CLI.
add_executable(test_kinematics test_forward_kinematics.cpp test_inverse_kinematics.cpp)
target_link_libraries(test_kinematics PRIVATE armbench_kinematics GTest::gtest_main armbench_warnings)
gtest_discover_tests(test_kinematics)

add_executable(test_kinematics_urdf test_urdf_limits.cpp)
target_link_libraries(test_kinematics_urdf PRIVATE armbench_kinematics armbench_model GTest::gtest_main
                      armbench_warnings)
target_compile_definitions(test_kinematics_urdf PRIVATE
                           ARMBENCH_TEST_URDF="${PROJECT_SOURCE_DIR}/models/rvm1_slide.urdf")
gtest_discover_tests(test_kinematics_urdf)

# The CLI's first-line formats (numbers only), negative positionals, and the unreachable error.
set(_num "-?[0-9]+\\.[0-9]+")
function(armbench_cli_test name)
  cmake_parse_arguments(T "STDOUT_EMPTY" "RC;FIRST_LINE;STDERR" "ARGS" ${ARGN})
  list(JOIN T_ARGS "|" joined)  # a ;-list would be split into separate ctest arguments
  set(defs -DBIN=$<TARGET_FILE:armbench> "-DARGS=${joined}" -DEXPECT_RC=${T_RC})
  if(DEFINED T_FIRST_LINE)
    list(APPEND defs "-DFIRST_LINE=${T_FIRST_LINE}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR=${T_STDERR}")
  endif()
  if(T_STDOUT_EMPTY)
    list(APPEND defs -DSTDOUT_EMPTY=1)
  endif()
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
armbench_cli_test(fk_zero_pose ARGS fk 0 0 0 0 0 0 RC 0 FIRST_LINE "^300\\.000000 -352\\.000000 550\\.000000$")
armbench_cli_test(fk_negative_values ARGS fk -430 60.83 57.84 -1.55 -56.28 0 RC 0
                  FIRST_LINE "^${_num} ${_num} ${_num}$")
armbench_cli_test(fk_wrong_count ARGS fk 1 2 3 RC nonzero STDERR "q: ")
armbench_cli_test(ik_case2_start ARGS ik 300 -240 300 RC 0
                  FIRST_LINE "^-430\\.000000 60\\.83[0-9]* 57\\.8[34][0-9]* -1\\.5[45][0-9]* -56\\.2[78][0-9]* 0\\.000000$")
armbench_cli_test(ik_case2_end ARGS ik 500 -480 570 RC 0
                  FIRST_LINE "^200\\.000000 -?0\\.000000 34\\.[34][0-9]* -57\\.8[67][0-9]* 23\\.4[67][0-9]* 0\\.000000$")
armbench_cli_test(ik_wrist_roll ARGS ik 350 -400 400 --q6 -45 RC 0 FIRST_LINE "^${_num} ${_num} ${_num} ${_num} ${_num} -45\\.000000$")
armbench_cli_test(ik_unreachable ARGS ik 300 -900 300 RC 1
                  STDERR "^unreachable: tool target \\(300\\.000, -900\\.000, 300\\.000\\) mm: out of reach" STDOUT_EMPTY)
armbench_cli_test(ik_joint_limit ARGS ik 1500 -240 300 RC 1 STDERR "^unreachable: .*joint J1 \\(slide\\)" STDOUT_EMPTY)
armbench_cli_test(ik_missing_urdf ARGS ik 300 -240 300 --urdf /nonexistent/robot.urdf RC 2
                  STDERR "armbench: error: .*nonexistent" STDOUT_EMPTY)
