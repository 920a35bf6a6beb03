# The `armbench` program: main.cpp plus one cmd_<name>.cpp per subcommand, each linking only the
# layers it uses (listed in the cmd_<name>.cmake beside it when it needs more than the defaults).
find_package(CLI11 REQUIRED)
file(GLOB ARMBENCH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(armbench main.cpp ${ARMBENCH_COMMAND_SOURCES})
target_include_directories(armbench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench PRIVATE CLI11::CLI11 armbench_common armbench_params armbench_plant_options armbench_warnings)
foreach(lib armbench_control armbench_kinematics armbench_trajectory armbench_model armbench_plant
            armbench_experiment armbench_identify armbench_render)
  if(TARGET ${lib})
    target_link_libraries(armbench PRIVATE ${lib})
  endif()
endforeach()
# Keep the output at build/<preset>/armbench as the README promises.
set_target_properties(armbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS armbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/man/armbench.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)  # armbench(1)
