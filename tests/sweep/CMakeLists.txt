# Tests of the sweeps (src/sweep).
#   test_sweep        classification on constructed signals, draws, point numbering, bad sweep files
#   sweep.cli         one machine: --jobs 1 / 2 and three shards + merge give one byte-identical
#                     table; a killed sweep resumes; bad shards, foreign or incomplete merges refused
#   sweep.slurm       a real one-node Slurm (munged, slurmctld, slurmd as root): an 8-task array of
#                     tests/sweep/data/tiny.yaml through `armbench sweep slurm`, byte-identical to the
#                     local table (skipped, exit 77, without root or slurm-wlm)
add_executable(test_sweep test_sweep.cpp)
target_link_libraries(test_sweep PRIVATE armbench_sweep GTest::gtest_main armbench_warnings)
target_compile_definitions(test_sweep PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sweep WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS "sweep"
                     DISCOVERY_TIMEOUT 60)

add_test(NAME sweep.cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh $<TARGET_FILE:armbench> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch_sweep_cli)
set_tests_properties(sweep.cli PROPERTIES LABELS "sweep;cli" TIMEOUT 300)

add_test(NAME sweep.slurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:armbench> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch_sweep_slurm)
set_tests_properties(sweep.slurm PROPERTIES LABELS "sweep;slurm" TIMEOUT 180 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)
