# armbench_render: off-screen pictures of the robot (OSMesa behind the RenderSurface interface,
# libpng), the per-case stills / frame sequence / MP4 (Fig. 10(b) is a plot of scripts/plot).
# Link -lOSMesa only, never -lGL (docs/references.md section 5: adding libGL breaks glGetString).
if(NOT ARMBENCH_BUILD_RENDER)
  return()
endif()
pkg_check_modules(ARMBENCH_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(ARMBENCH_LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_library(armbench_render STATIC
  image.cpp
  png_writer.cpp
  osmesa_surface.cpp
  camera.cpp
  mesh.cpp
  gl_scene_renderer.cpp
  text_overlay.cpp
  robot_drawing.cpp
  run_timeseries.cpp
  video_encoder.cpp
  case_renderings.cpp)
target_include_directories(armbench_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench_render
  PUBLIC armbench_common armbench_model armbench_results_format Eigen3::Eigen
  PRIVATE PkgConfig::ARMBENCH_OSMESA PkgConfig::ARMBENCH_LIBPNG armbench_warnings)
# The armbench program lists the `render` subcommand and draws pictures after run/reproduce only in
# a build with the renderer (src/app).
target_compile_definitions(armbench_render PUBLIC ARMBENCH_HAVE_RENDER=1)
