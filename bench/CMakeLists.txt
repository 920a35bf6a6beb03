find_package(benchmark REQUIRED)
# bench_render only in a build with the renderer.
# MuJoCo is bench_plant's reference engine (the same robot, the same step); only this benchmark
# and the cross-engine test link it (tests/plant/mujoco_reference.hpp).
find_package(mujoco 2.2 REQUIRED)
add_executable(bench_plant bench_plant.cpp ${PROJECT_SOURCE_DIR}/tests/plant/mujoco_reference.cpp)
target_include_directories(bench_plant PRIVATE ${PROJECT_SOURCE_DIR}/tests/plant)
target_link_libraries(bench_plant PRIVATE armbench_plant mujoco::mujoco benchmark::benchmark armbench_warnings)
add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE armbench_control benchmark::benchmark armbench_warnings)
if(ARMBENCH_BUILD_RENDER)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE armbench_render benchmark::benchmark armbench_warnings)
endif()
