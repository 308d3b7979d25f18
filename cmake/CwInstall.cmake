# Installs the headers, the CMake package (cw::cw, and cw::reference when it is built) and the
# pkg-config file of the header-only library. The CMake package and cw.pc are relocatable.
include(CMakePackageConfigHelpers)

set(CW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/cw CACHE STRING
    "Where cwConfig.cmake is installed (relative to the prefix)")
# The library is header-only, so its pkg-config file is architecture-independent.
set(CW_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_DATADIR}/pkgconfig CACHE STRING
    "Where cw.pc is installed (relative to the prefix)")

install(DIRECTORY include/cw DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(cw_installed_targets cw)
if(CW_HAS_CVODE)
  list(APPEND cw_installed_targets cw_reference)
endif()
install(TARGETS ${cw_installed_targets} EXPORT cwTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT cwTargets NAMESPACE cw:: DESTINATION ${CW_INSTALL_CMAKEDIR})

configure_package_config_file(cmake/cwConfig.cmake.in ${PROJECT_BINARY_DIR}/cwConfig.cmake
  INSTALL_DESTINATION ${CW_INSTALL_CMAKEDIR})
# cw::reference is a compiled library, so the package as a whole is not arch-independent.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cwConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cwConfig.cmake ${PROJECT_BINARY_DIR}/cwConfigVersion.cmake
  DESTINATION ${CW_INSTALL_CMAKEDIR})

# cw.pc: the header-only library (include dir + eigen3). The prefix is found from the file's own
# place (${pcfiledir}), so an installed tree can be moved.
file(RELATIVE_PATH cw_pc_to_prefix ${CMAKE_INSTALL_PREFIX}/${CW_INSTALL_PKGCONFIGDIR}
     ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" cw_pc_to_prefix "${cw_pc_to_prefix}")
configure_file(cmake/cw.pc.in ${PROJECT_BINARY_DIR}/cw.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cw.pc DESTINATION ${CW_INSTALL_PKGCONFIGDIR})
