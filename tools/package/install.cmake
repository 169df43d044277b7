# What `cmake --install build --prefix DIR` and `cpack -G DEB` install
# (docs/sdk.md, "Install"): the programs, swarmsim's own files under
# share/swarmsim (which an installed program finds next to itself), and the
# SDK: the control API's headers, its library, a CMake package and a
# pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS swarmsim swarmsim-host EXPORT swarmsimTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(swarmsim-host PROPERTIES EXPORT_NAME host)
set_target_properties(swarmsim_control PROPERTIES EXPORT_NAME control)
install(TARGETS swarmsim_control EXPORT swarmsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/control/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmsim/control
        FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/generated/swarmsim/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmsim)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${SWARMSIM_INSTALL_DATADIR}/models)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${SWARMSIM_INSTALL_DATADIR}/scenarios)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_report.py ${PROJECT_SOURCE_DIR}/tools/compare_tiers.py
        DESTINATION ${SWARMSIM_INSTALL_DATADIR}/tools)
install(DIRECTORY DESTINATION ${SWARMSIM_INSTALL_PLUGINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
        PATTERN build EXCLUDE)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/swarmsim)
install(EXPORT swarmsimTargets NAMESPACE swarmsim:: DESTINATION ${config_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/swarmsimConfig.cmake.in
  ${CMAKE_BINARY_DIR}/package/swarmsimConfig.cmake INSTALL_DESTINATION ${config_dir}
  PATH_VARS SWARMSIM_INSTALL_PLUGINDIR)
# A plugin built against 0.N.x loads into 0.N.y, y >= x: the same minor version.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/swarmsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/swarmsimConfig.cmake
              ${CMAKE_BINARY_DIR}/package/swarmsimConfigVersion.cmake DESTINATION ${config_dir})

set(pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH SWARMSIM_PC_TO_PREFIX /prefix/${pc_dir} /prefix)
string(REGEX REPLACE "/$" "" SWARMSIM_PC_TO_PREFIX "${SWARMSIM_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/swarmsim.pc.in ${CMAKE_BINARY_DIR}/package/swarmsim.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/package/swarmsim.pc DESTINATION ${pc_dir})

# cpack -G DEB: one package with the programs and the SDK; Debian's own
# libraries as dependencies (dpkg-shlibdeps), and what the programs run.
set(CPACK_PACKAGE_NAME swarmsim)
set(CPACK_PACKAGE_VENDOR "swarmsim")
set(CPACK_PACKAGE_CONTACT "swarmsim developers <swarmsim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D simulator for heterogeneous robot swarms, with its controller SDK")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "ffmpeg, fonts-dejavu-core, g++, cmake, pkg-config")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
