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
# -Werror is for our own CI; a project that embeds cw (add_subdirectory) gets the warnings only.
option(CW_WERROR "Treat warnings as errors on cw's own targets" ${CW_IS_TOP_LEVEL})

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

# Warnings (as errors with CW_WERROR), and optional sanitizers, on our own targets only: cw::warnings
# is linked PRIVATE (never part of cw::cw's interface) and is not installed.
add_library(cw_warnings INTERFACE)
add_library(cw::warnings ALIAS cw_warnings)
target_compile_options(cw_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion)
if(CW_WERROR)
  target_compile_options(cw_warnings INTERFACE -Werror)
  # GCC 12 at -O2/-O3 reports Eigen's unaligned 4-float packet loads of 3-vectors as -Warray-bounds
  # (a known false positive of that compiler with Eigen 3.4); keep it visible, not fatal.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
    target_compile_options(cw_warnings INTERFACE -Wno-error=array-bounds)
  endif()
endif()
if(CW_SANITIZE)
  target_compile_options(cw_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer)
  target_link_options(cw_warnings INTERFACE -fsanitize=address,undefined)
endif()

# --- the vectorized batch kernels (src/simd/, cmake/CwSimd.cmake) ----------------------------------
include(CwSimd)

# --- the compiled CVODE reference (src/) ---------------------------------------------------------
include(CwSundials)
cw_find_sundials()  # sets CW_HAS_CVODE, and says why not when SUNDIALS cannot be used
if(CW_HAS_CVODE)
  add_subdirectory(src)
  # Installed as cw::reference (find_package(cw COMPONENTS reference)). When nothing installs it
  # (cw as a subproject), it is built only if something links it.
  set_target_properties(cw_reference PROPERTIES EXPORT_NAME reference)
  if(NOT CW_INSTALL)
    set_target_properties(cw_reference PROPERTIES EXCLUDE_FROM_ALL ON)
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
  include(CwInstall)
endif()
