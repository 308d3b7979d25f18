cmake_minimum_required(VERSION 3.18)
project(cw_consumer_add_subdirectory LANGUAGES CXX)
# CW_SOURCE_DIR: the cw checkout. As a subproject cw builds no tests and installs nothing.
add_subdirectory(${CW_SOURCE_DIR} cw)
if(CW_BUILD_TESTS OR CW_INSTALL)
  message(FATAL_ERROR "cw as a subproject must default CW_BUILD_TESTS and CW_INSTALL to OFF")
endif()
add_executable(consumer ../main.cpp)
target_link_libraries(consumer PRIVATE cw::cw)
