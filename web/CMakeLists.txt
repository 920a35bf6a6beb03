# The dashboard page of `armbench serve`, bundled by esbuild (web/build.mjs) into
# ${PROJECT_BINARY_DIR}/web at build time from the npm packages pinned in package-lock.json
# (installed by scripts/setup: `npm ci` in web/). Without node or web/node_modules the page is not
# built and `armbench serve` says so; everything else builds.
find_program(ARMBENCH_NODE node)
file(GLOB ARMBENCH_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
if(ARMBENCH_NODE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild)
  add_custom_command(
    OUTPUT ${PROJECT_BINARY_DIR}/web/app.js ${PROJECT_BINARY_DIR}/web/index.html
    COMMAND ${ARMBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${PROJECT_BINARY_DIR}/web
    DEPENDS ${ARMBENCH_WEB_SOURCES} build.mjs index.html style.css package-lock.json
            ${PROJECT_SOURCE_DIR}/models/rvm1_slide.urdf
    COMMENT "Bundling the dashboard page into ${PROJECT_BINARY_DIR}/web"
    VERBATIM)
  add_custom_target(armbench_web ALL DEPENDS ${PROJECT_BINARY_DIR}/web/app.js)
  set(ARMBENCH_HAVE_WEB ON PARENT_SCOPE)
else()
  message(WARNING "armbench: the dashboard page is not built (needs node and `npm ci` in web/; scripts/setup does both)")
  set(ARMBENCH_HAVE_WEB OFF PARENT_SCOPE)
endif()
