# The committed results/ against its data dictionary results/DATA.md: every CSV loads with
# pandas.read_csv and no options, with the documented columns and dtypes; every manifest field is
# documented (python3-pandas, installed by scripts/setup).
add_test(NAME results.data_dictionary_matches_files
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_results_data.py ${PROJECT_SOURCE_DIR}/results)
set_tests_properties(results.data_dictionary_matches_files PROPERTIES LABELS results)

# The check is not vacuous: a results tree whose metrics.csv has a column DATA.md does not list fails.
set(_doctored ${CMAKE_CURRENT_BINARY_DIR}/doctored_results)
add_test(NAME results.data_dictionary_flags_an_undocumented_column
         COMMAND sh -c "rm -rf '${_doctored}' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/tests/render/make_fake_results.py' '${_doctored}' && sed 's/error_unit/unit_of_error/' '${PROJECT_SOURCE_DIR}/results/DATA.md' > '${_doctored}/DATA.md' && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_results_data.py' '${_doctored}'; test $? -eq 1 && echo EXIT_ONE")
set_tests_properties(results.data_dictionary_flags_an_undocumented_column PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL: case1/metrics.csv: columns .*EXIT_ONE" LABELS results)
