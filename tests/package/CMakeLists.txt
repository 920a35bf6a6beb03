# The installed C++ package (cmake/armbench_package.cmake) used from outside the tree: install into
# a scratch prefix, compile every public header alone, build and run a find_package consumer and a
# pkg-config consumer. About 40 s on 2 cores (header checks and two small builds).
add_test(NAME package.install_and_consume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(package.install_and_consume PROPERTIES LABELS "package" TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "package: ok")
