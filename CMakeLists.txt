cmake_minimum_required(VERSION 3.18)
project(cw VERSION 0.1.0 LANGUAGES CXX DESCRIPTION
  "Clohessy-Wiltshire relative motion under variable-mass thrust")

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CW_IS_TOP_LEVEL ON)
else()
  set(CW_IS_TOP_LEVEL OFF)
endif()

option(CW_BUILD_TESTS "Build the C++ tests and consumer checks" ${CW_IS_TOP_LEVEL})
option(CW_BUILD_BENCH "Build the Google Benchmark suite" OFF)
option(CW_BUILD_PYTHON "Build the cwpy Python extension" OFF)
option(CW_INSTALL "Install the headers and the CMake package" ${CW_IS_TOP_LEVEL})
option(CW_WITH_CVODE "Build the SUNDIALS CVODE reference integrator when SUNDIALS is found" ON)
option(CW_SANITIZE "Build our targets with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

# The extension's Python comes first: under scikit-build-core it is the build's interpreter, and the
# Eigen fallback (cmeel-eigen in that interpreter's site-packages) and pybind11 both use it.
if(CW_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(CwEigen)
cw_find_eigen()

# --- the header-only library -------------------------------------------------------------------
add_library(cw INTERFACE)
add_library(cw::cw ALIAS cw)
target_compile_features(cw INTERFACE cxx_std_17)
target_include_directories(cw INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cw INTERFACE Eigen3::Eigen)

# Warnings as errors, and optional sanitizers, on our own targets only.
add_library(cw_warnings INTERFACE)
target_compile_options(cw_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Werror)
# GCC 12 at -O2/-O3 reports Eigen's unaligned 4-float packet loads of 3-vectors as -Warray-bounds
# (a known false positive of that compiler with Eigen 3.4); keep it visible, not fatal.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  target_compile_options(cw_warnings INTERFACE -Wno-error=array-bounds)
endif()
if(CW_SANITIZE)
  target_compile_options(cw_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer)
  target_link_options(cw_warnings INTERFACE -fsanitize=address,undefined)
endif()

# --- the compiled CVODE reference (src/) ---------------------------------------------------------
set(CW_HAS_CVODE OFF)
if(CW_WITH_CVODE)
  find_package(SUNDIALS 6 QUIET COMPONENTS cvode nvecserial)
  # src/ links SUNDIALS statically (no runtime libsundials dependency in the extension), so a
  # SUNDIALS built without its static libraries counts as not found.
  if(SUNDIALS_FOUND AND TARGET SUNDIALS::cvode_static AND TARGET SUNDIALS::nvecserial_static
     AND TARGET SUNDIALS::sunmatrixdense_static)
    set(CW_HAS_CVODE ON)
    add_subdirectory(src)
  else()
    message(STATUS "cw: SUNDIALS CVODE (with static libraries) not found; "
                   "the reference integrator is not built")
  endif()
endif()

if(CW_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

if(CW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CW_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(CW_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/cw DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS cw EXPORT cwTargets)
  install(EXPORT cwTargets NAMESPACE cw:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cw)
  configure_package_config_file(cmake/cwConfig.cmake.in ${PROJECT_BINARY_DIR}/cwConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cw)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cwConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/cwConfig.cmake ${PROJECT_BINARY_DIR}/cwConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cw)
endif()
