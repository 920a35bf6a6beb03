find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per layer, each owning its own CMakeLists.txt; absent layers are skipped.
foreach(layer common control kinematics trajectory model plant experiment identify render app hw)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
