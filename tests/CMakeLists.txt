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

# The header-only core compiles without exceptions and RTTI (flight-software builds).
add_library(cw_no_exceptions_check OBJECT compile/no_exceptions.cpp)
target_link_libraries(cw_no_exceptions_check PRIVATE cw::cw cw_warnings)
target_compile_options(cw_no_exceptions_check PRIVATE -fno-exceptions -fno-rtti)
add_dependencies(cw_tests cw_no_exceptions_check)

# A swapped (time, mean motion) call must not compile (docs/conventions.md): each case is a target
# outside ALL, built by its test; case 0 is the control that must build, the others must fail with
# the compiler's own reason (no matching overload, or the deprecated bare-number overload).
foreach(case 0 1 2 3)
  add_library(cw_mean_motion_case_${case} OBJECT EXCLUDE_FROM_ALL compile/swapped_mean_motion.cpp)
  target_link_libraries(cw_mean_motion_case_${case} PRIVATE cw::cw cw_warnings)
  target_compile_definitions(cw_mean_motion_case_${case} PRIVATE CW_CASE=${case})
  add_test(NAME compile:mean_motion:${case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target cw_mean_motion_case_${case})
  if(NOT case EQUAL 0)
    set_tests_properties(compile:mean_motion:${case} PROPERTIES
                         PASS_REGULAR_EXPRESSION "no matching function for call|is deprecated")
  endif()
endforeach()

# Consumer checks: cw used through find_package (after an install) and through add_subdirectory.
if(CW_INSTALL)
  set(cw_consumer_dir ${CMAKE_CURRENT_BINARY_DIR}/consumer)
  add_test(NAME consumer:install
           COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${cw_consumer_dir}/prefix)
  set_tests_properties(consumer:install PROPERTIES FIXTURES_SETUP cw_installed)
  add_test(NAME consumer:find_package
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package
                   -DBINARY=${cw_consumer_dir}/find_package
                   "-DARGS=-DCMAKE_PREFIX_PATH=${cw_consumer_dir}/prefix"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/build_and_run.cmake)
  set_tests_properties(consumer:find_package PROPERTIES FIXTURES_REQUIRED cw_installed)
endif()
add_test(NAME consumer:add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/add_subdirectory
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer/add_subdirectory
                 "-DARGS=-DCW_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/build_and_run.cmake)

# The Python layer: pytest with the interpreter that has cwpy installed (CW_PYTEST_PYTHON).
set(CW_PYTEST_PYTHON "" CACHE FILEPATH "Python interpreter with cwpy installed; runs tests/python under ctest")
if(CW_PYTEST_PYTHON)
  add_test(NAME python:pytest
           COMMAND ${CW_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
