find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per layer, each owning its own CMakeLists.txt (src/common is tested through its users).
foreach(layer control kinematics trajectory model plant experiment export identify sweep render dashboard app lint results package
        python)
  add_subdirectory(${layer})
endforeach()
if(ARMBENCH_BUILD_HW)
  add_subdirectory(hw)
endif()
