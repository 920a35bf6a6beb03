# Tests of the render layer (GoogleTest), of `armbench render` and of scripts/plot on a small
# synthetic results tree generated in the build directory.
if(NOT ARMBENCH_BUILD_RENDER)
  return()
endif()

add_executable(test_render test_render_pose.cpp test_render_errors.cpp)
target_link_libraries(test_render PRIVATE armbench_render armbench_model GTest::gtest_main armbench_warnings)
target_compile_definitions(test_render PRIVATE
  ARMBENCH_TEST_URDF="${PROJECT_SOURCE_DIR}/models/rvm1_slide.urdf"
  ARMBENCH_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
gtest_discover_tests(test_render PROPERTIES LABELS render)

# A tiny results tree in the exact shared-design CSV formats (generator beside this file).
set(ARMBENCH_FAKE_RESULTS ${CMAKE_CURRENT_BINARY_DIR}/fake_results)
add_test(NAME render.make_fake_results
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_fake_results.py ${ARMBENCH_FAKE_RESULTS})
set_tests_properties(render.make_fake_results PROPERTIES FIXTURES_SETUP render_fake_results LABELS render)

add_test(NAME render.plot_script_writes_every_figure
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_outputs.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot ${ARMBENCH_FAKE_RESULTS})
set_tests_properties(render.plot_script_writes_every_figure PROPERTIES
  FIXTURES_REQUIRED render_fake_results LABELS "render;plot")

set(urdf ${PROJECT_SOURCE_DIR}/models/rvm1_slide.urdf)
set(out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
# Stills, frames and the MP4 (when ffmpeg is installed); no hand-drawn square figure (scripts/plot's).
add_test(NAME render.cli_case3_writes_pictures
         COMMAND sh -c "rm -rf '${out}' && '$<TARGET_FILE:armbench>' render --case '${ARMBENCH_FAKE_RESULTS}/case3' --out '${out}' --model '${urdf}' --size 320x240 && for f in still_start.png still_end.png frames/frame_00000.png frames/frame_00025.png; do test -s '${out}'/$f || { echo missing $f; exit 1; }; done && { ! command -v ffmpeg >/dev/null || test -s '${out}/motion.mp4'; } && test ! -e '${out}/square_paths.png'")
set_tests_properties(render.cli_case3_writes_pictures PROPERTIES FIXTURES_REQUIRED render_fake_results LABELS render)
# Chosen samples only.
add_test(NAME render.cli_chosen_samples
         COMMAND sh -c "rm -rf '${out}_samples' && '$<TARGET_FILE:armbench>' render --case '${ARMBENCH_FAKE_RESULTS}/case1' --out '${out}_samples' --model '${urdf}' --controller sofc --cycle 3 --frames 0,0.5 --size 160x120 && test -s '${out}_samples/sample_t0.000.png' && test -s '${out}_samples/sample_t0.500.png'")
set_tests_properties(render.cli_chosen_samples PROPERTIES FIXTURES_REQUIRED render_fake_results LABELS render)
# Bad input: a clear message and a non-zero exit.
add_test(NAME render.cli_missing_csv_fails
         COMMAND sh -c "'$<TARGET_FILE:armbench>' render --case '${ARMBENCH_FAKE_RESULTS}/case2' --controller flc --out '${out}_bad' --model '${urdf}' 2>'${out}_bad.err'; rc=$?; cat '${out}_bad.err'; test $rc -ne 0 && grep -q 'has no timeseries_flc_c<N>.csv' '${out}_bad.err'")
set_tests_properties(render.cli_missing_csv_fails PROPERTIES FIXTURES_REQUIRED render_fake_results LABELS render)
add_test(NAME render.cli_bad_size_fails
         COMMAND sh -c "'$<TARGET_FILE:armbench>' render --case '${ARMBENCH_FAKE_RESULTS}/case3' --size 640by480 --out '${out}_size' --model '${urdf}' 2>'${out}_size.err'; rc=$?; cat '${out}_size.err'; test $rc -ne 0 && grep -q -- '--size' '${out}_size.err'")
set_tests_properties(render.cli_bad_size_fails PROPERTIES FIXTURES_REQUIRED render_fake_results LABELS render)

# A rendering that fails inside `armbench run` (here: an ffmpeg on PATH that exits 1, after the
# stills and frames of the PID baseline were drawn) keeps every number: exit code 4, metrics.csv
# and the time series are there, and the error names the cause. The pictures are all or none
# (app/case_pictures.hpp): no still, no frame and no partial directory is left beside the numbers.
set(fake_bin ${CMAKE_CURRENT_BINARY_DIR}/failing_ffmpeg_bin)
file(MAKE_DIRECTORY ${fake_bin})
file(WRITE ${fake_bin}/ffmpeg "#!/bin/sh\necho 'ffmpeg stand-in: failing on purpose' >&2\nexit 1\n")
file(CHMOD ${fake_bin}/ffmpeg PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(run_out ${CMAKE_CURRENT_BINARY_DIR}/run_render_fails)
add_test(NAME render.run_keeps_numbers_when_rendering_fails
         COMMAND sh -c "rm -rf '${run_out}' && PATH='${fake_bin}':\"$PATH\" '$<TARGET_FILE:armbench>' run '${PROJECT_SOURCE_DIR}/experiments/case1.yaml' --controllers pid --out '${run_out}' --quiet 2>'${run_out}.err'; rc=$?; cat '${run_out}.err'; test $rc -eq 4 && test -s '${run_out}/metrics.csv' && test -s '${run_out}/timeseries_pid_c1.csv' && test ! -e '${run_out}/still_start.png' && test ! -e '${run_out}/frames' && test ! -e '${run_out}/.pictures.partial' && grep -q 'rendering failed (numbers kept, no pictures): ffmpeg failed' '${run_out}.err'")
set_tests_properties(render.run_keeps_numbers_when_rendering_fails PROPERTIES LABELS render)
