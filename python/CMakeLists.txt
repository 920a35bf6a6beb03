# The Python module `armbench` (issue 16): the C++ extension armbench._core (pybind11, src/*.cpp)
# and the pure-Python package around it (armbench/: run() with pandas DataFrames, the
# gymnasium-style Env, spaces). In the build tree the package is assembled under
# <build>/python/armbench, so `PYTHONPATH=<build>/python python3 -c "import armbench"` works;
# `cmake --install` puts it in <prefix>/${ARMBENCH_PYTHON_INSTALL_DIR}/armbench (component python).
# Debian's python3 (where python3-pybind11, -numpy and -pandas are, scripts/setup), not a pyenv shim
# that may come first on PATH; -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(ARMBENCH_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the armbench Python package, relative to the prefix")
set(ARMBENCH_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/armbench)

pybind11_add_module(armbench_python MODULE NO_EXTRAS  # no LTO: the libraries it links are not LTO objects
  src/module.cpp
  src/errors.cpp
  src/model_binding.cpp
  src/plant_binding.cpp
  src/controller_binding.cpp
  src/case_binding.cpp
  src/run_binding.cpp
  src/export_binding.cpp)
target_include_directories(armbench_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench_python PRIVATE armbench_experiment armbench_export armbench_warnings)
target_compile_definitions(armbench_python PRIVATE ARMBENCH_VERSION="${PROJECT_VERSION}")
set_target_properties(armbench_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${ARMBENCH_PYTHON_BUILD_DIR})

# The pure-Python files, copied next to the extension (a build step, so an edit is picked up).
set(ARMBENCH_PYTHON_FILES __init__.py _paths.py results.py env.py spaces.py)
set(_copied)
foreach(f ${ARMBENCH_PYTHON_FILES})
  add_custom_command(OUTPUT ${ARMBENCH_PYTHON_BUILD_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/armbench/${f}
                             ${ARMBENCH_PYTHON_BUILD_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/armbench/${f})
  list(APPEND _copied ${ARMBENCH_PYTHON_BUILD_DIR}/${f})
endforeach()
add_custom_target(armbench_python_files ALL DEPENDS ${_copied})
add_dependencies(armbench_python armbench_python_files)

install(TARGETS armbench_python LIBRARY DESTINATION ${ARMBENCH_PYTHON_INSTALL_DIR}/armbench COMPONENT python)
list(TRANSFORM ARMBENCH_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/armbench/ OUTPUT_VARIABLE _sources)
install(FILES ${_sources} DESTINATION ${ARMBENCH_PYTHON_INSTALL_DIR}/armbench COMPONENT python)
