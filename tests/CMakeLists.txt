find_package(Catch2 2 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${Catch2_DIR})
include(Catch)

# Header-only core: every tests/cw/*.cpp goes into one binary.
file(GLOB_RECURSE cw_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cw/*.cpp)
add_executable(cw_tests ${cw_test_sources})
target_link_libraries(cw_tests PRIVATE cw::cw cw_warnings Catch2::Catch2WithMain)
target_compile_definitions(cw_tests PRIVATE CW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(cw_tests TEST_PREFIX "cw:")

# Compiled CVODE reference.
if(CW_HAS_CVODE)
  file(GLOB_RECURSE cw_reference_test_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
  add_executable(cw_reference_tests ${cw_reference_test_sources})
  target_link_libraries(cw_reference_tests PRIVATE cw::reference cw_warnings Catch2::Catch2WithMain)
  catch_discover_tests(cw_reference_tests TEST_PREFIX "reference:")
endif()
