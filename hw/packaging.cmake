# Debian package of the hardware target: `cpack -G DEB` in the build directory (preset hw:
# build/hw) gives armbench-rt_<version>_<arch>.deb with
#   <bindir>/armbench-rt                              the program (statically linked armbench layers)
#   <sysconfdir>/armbench/rt.yaml                     hardware config (a dpkg conffile)
#   <datadir>/armbench/experiments/*.yaml             the case files the simulator runs
#   <datadir>/armbench/models/*                       URDF + actuator data (counts per unit, virtual card)
#   <prefix>/lib/systemd/system/armbench-rt.service   SCHED_FIFO, LimitMEMLOCK=infinity, LimitRTPRIO
# Only the `rt` component is packaged, so the simulator's own install rules stay out of it.
# Configure with -DCMAKE_INSTALL_PREFIX=/usr for a package that installs under /usr and /etc
# (the default /usr/local gives /usr/local/etc/armbench; systemd reads /usr/local/lib/systemd too).
set(ARMBENCH_RT_CONF_DIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/armbench)
set(ARMBENCH_RT_SHARE_DIR ${CMAKE_INSTALL_FULL_DATADIR}/armbench)
# The installed config names the actuator file relative to itself, so a package extracted into a
# scratch root (scripts/flash --root) is self-consistent.
file(RELATIVE_PATH ARMBENCH_RT_ACTUATORS_REL ${ARMBENCH_RT_CONF_DIR}
     ${ARMBENCH_RT_SHARE_DIR}/models/rvm1_slide.actuators.yaml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/config/rt.yaml ARMBENCH_RT_YAML)
string(REPLACE "actuators: ../../models/rvm1_slide.actuators.yaml" "actuators: ${ARMBENCH_RT_ACTUATORS_REL}"
       ARMBENCH_RT_YAML "${ARMBENCH_RT_YAML}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/rt.yaml CONTENT "${ARMBENCH_RT_YAML}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/rt.yaml)
set(ARMBENCH_RT_BINARY ${CMAKE_INSTALL_FULL_BINDIR}/armbench-rt)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/packaging/armbench-rt.service.in
               ${CMAKE_CURRENT_BINARY_DIR}/armbench-rt.service @ONLY)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/conffiles "${ARMBENCH_RT_CONF_DIR}/rt.yaml\n")

install(TARGETS armbench-rt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT rt)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rt.yaml DESTINATION ${ARMBENCH_RT_CONF_DIR} COMPONENT rt)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/armbench/experiments
        COMPONENT rt OPTIONAL FILES_MATCHING PATTERN "case*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/armbench/models
        COMPONENT rt FILES_MATCHING PATTERN "*.urdf" PATTERN "*.yaml")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/armbench-rt.service DESTINATION lib/systemd/system COMPONENT rt)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}-rt COMPONENT rt)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME armbench)
set(CPACK_PACKAGE_VENDOR "armbench")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "armbench maintainers <armbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "armbench-rt: SFRBFNC/SOFC robot controller on an ADLINK PCI-8136, 200 Hz real-time loop")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL rt)
set(CPACK_DEBIAN_RT_PACKAGE_NAME armbench-rt)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RT_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_BINARY_DIR}/conffiles)
set(CPACK_OUTPUT_FILE_PREFIX ${PROJECT_BINARY_DIR}/packages)
include(CPack)
