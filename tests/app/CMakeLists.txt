# Tests of the `armbench` program itself.

# The committed parameter reference is what the schemas generate (regenerate it with
# `build/release/armbench params --out docs/parameters.md --force` from the repository root).
add_test(NAME ParameterReference.IsCurrent
         COMMAND armbench params --actuators ${PROJECT_SOURCE_DIR}/models/rvm1_slide.actuators.yaml
                 --check ${PROJECT_SOURCE_DIR}/docs/parameters.md)
# ... and the check does fail on a copy that differs (any other markdown file).
add_test(NAME ParameterReference.DetectsAStaleCopy
         COMMAND armbench params --actuators ${PROJECT_SOURCE_DIR}/models/rvm1_slide.actuators.yaml
                 --check ${PROJECT_SOURCE_DIR}/models/README.md)
set_tests_properties(ParameterReference.DetectsAStaleCopy PROPERTIES PASS_REGULAR_EXPRESSION "is stale")
set_tests_properties(ParameterReference.IsCurrent ParameterReference.DetectsAStaleCopy PROPERTIES LABELS "cli")

# The bad-input corpus (issue 12): each entry's documented exit status and message, nothing written.
add_test(NAME BadInput.CorpusExitCodesAndMessages
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:armbench> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch_bad_input)
set_tests_properties(BadInput.CorpusExitCodesAndMessages PROPERTIES LABELS "cli" TIMEOUT 300)
# Every cmd_<name>.cpp of src/app is a subcommand the program lists (cli_program.cpp's all_commands() and
# src/app/CMakeLists.txt name each one; a file missing from either would be a dead subcommand).
# `render` only in a build with the renderer.
file(GLOB _armbench_command_files RELATIVE ${PROJECT_SOURCE_DIR}/src/app ${PROJECT_SOURCE_DIR}/src/app/cmd_*.cpp)
set(_armbench_commands "")
foreach(f ${_armbench_command_files})
  string(REGEX REPLACE "^cmd_(.*)\\.cpp$" "\\1" name ${f})
  if(NOT name STREQUAL "render" OR ARMBENCH_BUILD_RENDER)
    list(APPEND _armbench_commands ${name})
  endif()
endforeach()
add_test(NAME cli_every_command_file_is_a_subcommand
         COMMAND sh -c "help=$(\"$0\" --help) || exit 1; for c in \"$@\"; do printf '%s\\n' \"$help\" | grep -Eq \"^  $c +\" || { echo \"cmd_$c.cpp is not a subcommand of armbench\"; exit 1; }; done; echo ok"
                 $<TARGET_FILE:armbench> ${_armbench_commands})
set_tests_properties(cli_every_command_file_is_a_subcommand PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "^ok")
