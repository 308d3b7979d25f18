cmake_minimum_required(VERSION 3.18)
project(cw_consumer_add_subdirectory LANGUAGES CXX)
# CW_SOURCE_DIR: the cw checkout. As a subproject cw builds no tests, installs nothing, adds no
# -Werror, and builds its CVODE library only if something links it.
add_subdirectory(${CW_SOURCE_DIR} cw)
if(CW_BUILD_TESTS OR CW_INSTALL OR CW_WERROR)
  message(FATAL_ERROR "cw as a subproject must default CW_BUILD_TESTS, CW_INSTALL, CW_WERROR to OFF")
endif()
if(NOT TARGET cw::warnings)
  message(FATAL_ERROR "cw must name its warnings target cw::warnings")
endif()
get_target_property(cw_warning_flags cw::warnings INTERFACE_COMPILE_OPTIONS)
if(cw_warning_flags MATCHES "-Werror")
  message(FATAL_ERROR "cw::warnings leaks -Werror into a subproject build: ${cw_warning_flags}")
endif()
add_executable(consumer ../main.cpp)
target_link_libraries(consumer PRIVATE cw::cw)
# `consumer_built_only_what_it_links` (run after the build) checks that no cw_reference was built.
if(TARGET cw::reference)
  add_executable(consumer_built_only_what_it_links check_no_reference.cpp)
  target_compile_definitions(consumer_built_only_what_it_links PRIVATE
    "CW_REFERENCE_ARCHIVE=\"$<TARGET_FILE:cw::reference>\"")
endif()
