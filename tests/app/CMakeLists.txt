# Tests of the `armbench` program itself.

# The committed parameter reference is what the schemas generate (regenerate it with
# `build/release/armbench params --out docs/parameters.md` from the repository root).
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
