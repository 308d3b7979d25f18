find_package(Catch2 2 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${Catch2_DIR})
include(Catch)

# Header-only core: every tests/cw/*.cpp goes into one binary.
file(GLOB_RECURSE cw_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cw/*.cpp)
add_executable(cw_tests ${cw_test_sources})
target_link_libraries(cw_tests PRIVATE cw::cw cw::warnings Catch2::Catch2WithMain)
target_compile_definitions(cw_tests PRIVATE CW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(cw_tests TEST_PREFIX "cw:")

# Compiled CVODE reference.
if(CW_HAS_CVODE)
  file(GLOB_RECURSE cw_reference_test_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
  add_executable(cw_reference_tests ${cw_reference_test_sources})
  target_link_libraries(cw_reference_tests PRIVATE cw::reference cw::warnings Catch2::Catch2WithMain)
  catch_discover_tests(cw_reference_tests TEST_PREFIX "reference:")
endif()

# The header-only core compiles without exceptions and RTTI (flight-software builds). A compile
# check only, so not repeated in the sanitizer build (it would add ~3 min of compiling there).
if(NOT CW_SANITIZE)
  add_library(cw_no_exceptions_check OBJECT compile/no_exceptions.cpp)
  target_link_libraries(cw_no_exceptions_check PRIVATE cw::cw cw::warnings)
  target_compile_options(cw_no_exceptions_check PRIVATE -fno-exceptions -fno-rtti)
  add_dependencies(cw_tests cw_no_exceptions_check)
endif()

# A swapped (time, mean motion) call must not compile (docs/conventions.md): each case is a target
# outside ALL, built by its test; case 0 is the control that must build, the others must fail with
# the compiler's own reason (no matching overload, or the deprecated bare-number overload).
foreach(case 0 1 2 3)
  add_library(cw_mean_motion_case_${case} OBJECT EXCLUDE_FROM_ALL compile/swapped_mean_motion.cpp)
  target_link_libraries(cw_mean_motion_case_${case} PRIVATE cw::cw cw::warnings)
  target_compile_definitions(cw_mean_motion_case_${case} PRIVATE CW_CASE=${case})
  add_test(NAME compile:mean_motion:${case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target cw_mean_motion_case_${case})
  if(NOT case EQUAL 0)
    set_tests_properties(compile:mean_motion:${case} PROPERTIES
                         PASS_REGULAR_EXPRESSION "no matching function for call|is deprecated")
  endif()
endforeach()

# Consumer checks: cw used through find_package (after an install) and through add_subdirectory.
# Consumer checks: cw used through find_package (after an install; cw::reference too when it is
# built), through pkg-config, and through add_subdirectory.
if(CW_INSTALL)
  set(cw_consumer_dir ${CMAKE_CURRENT_BINARY_DIR}/consumer)
  add_test(NAME consumer:install
           COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${cw_consumer_dir}/prefix)
  set_tests_properties(consumer:install PROPERTIES FIXTURES_SETUP cw_installed)
  add_test(NAME consumer:find_package
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package
                   -DBINARY=${cw_consumer_dir}/find_package
                   "-DARGS=-DCMAKE_PREFIX_PATH=${cw_consumer_dir}/prefix;-DCW_CONSUMER_REFERENCE=${CW_HAS_CVODE};-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
                   "-DRUN=consumer$<$<BOOL:${CW_HAS_CVODE}>:;consumer_reference>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/build_and_run.cmake)
  add_test(NAME consumer:pkg-config
           COMMAND ${CMAKE_COMMAND} -DPREFIX=${cw_consumer_dir}/prefix
                   -DBINARY=${cw_consumer_dir}/pkg_config -DCXX=${CMAKE_CXX_COMPILER}
                   -DMAIN=${CMAKE_CURRENT_SOURCE_DIR}/consumer/main.cpp
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/pkg_config.cmake)
  set_tests_properties(consumer:find_package consumer:pkg-config PROPERTIES
                       FIXTURES_REQUIRED cw_installed)
endif()
# With clang (no OpenMP runtime on Debian), the SUNDIALS status line names the real reason.
find_program(CW_CLANGXX clang++)
if(CW_CLANGXX AND CW_HAS_CVODE)
  add_test(NAME cmake:sundials-reason-clang
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DCXX=${CW_CLANGXX}
                   -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer/sundials_clang
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/sundials_reason.cmake)
endif()
add_test(NAME consumer:add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/add_subdirectory
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer/add_subdirectory
                 "-DARGS=-DCW_SOURCE_DIR=${PROJECT_SOURCE_DIR};-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
                 "-DRUN=consumer$<$<BOOL:${CW_HAS_CVODE}>:;consumer_built_only_what_it_links>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/build_and_run.cmake)

# The Python layer: pytest with the interpreter that has cwpy installed (CW_PYTEST_PYTHON).
set(CW_PYTEST_PYTHON "" CACHE FILEPATH "Python interpreter with cwpy installed; runs tests/python under ctest")
if(CW_PYTEST_PYTHON)
  add_test(NAME python:pytest
           COMMAND ${CW_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

  # The README's code blocks (Python executed with that interpreter, C++ compiled and run) and its
  # links.
  get_target_property(cw_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(TRANSFORM cw_eigen_includes PREPEND "-I")
  list(JOIN cw_eigen_includes " " cw_eigen_flags)
  add_test(NAME readme:blocks
           COMMAND ${CW_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_readme.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(readme:blocks PROPERTIES
                       ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER};CW_CXX_FLAGS=${cw_eigen_flags}")

  # The API site (docs/sphinx), warnings as errors, when that interpreter has the docs extra.
  execute_process(COMMAND ${CW_PYTEST_PYTHON} -c "import sphinx, numpydoc"
                  RESULT_VARIABLE cw_no_sphinx OUTPUT_QUIET ERROR_QUIET)
  if(cw_no_sphinx)
    message(STATUS "cw: no sphinx/numpydoc in ${CW_PYTEST_PYTHON} (pip install .[docs]); "
                   "the docs:sphinx test is not added")
  else()
    add_test(NAME docs:sphinx
             COMMAND ${CW_PYTEST_PYTHON} -m sphinx -W --keep-going -q -b html
                     -d ${PROJECT_BINARY_DIR}/docs/doctrees
                     ${PROJECT_SOURCE_DIR}/docs/sphinx ${PROJECT_BINARY_DIR}/docs/html)
  endif()
endif()

# Generated library code is what its generator prints: the Si/Ci tables (tools/gen_sici_tables.py,
# needs mpmath, ~2 s; skipped without it).
if(CW_PYTEST_PYTHON)
  add_test(NAME tools:sici_tables
           COMMAND ${CW_PYTEST_PYTHON} ${PROJECT_SOURCE_DIR}/tools/gen_sici_tables.py
                   --check ${PROJECT_SOURCE_DIR}/include/cw/detail/sici_tables.hpp)
  set_tests_properties(tools:sici_tables PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The vectorized batch kernels against the scalar paths, each instruction-set level forced in turn
# (CW_SIMD; a level this machine lacks is reported and not tested).
add_executable(cw_simd_tests simd/test_simd.cpp simd/test_simd_sici.cpp simd/test_simd_linear_mass.cpp
                             simd/test_simd_monte_carlo.cpp simd/test_collision_lanes.cpp
                             simd/test_collision_map.cpp)
target_compile_definitions(cw_simd_tests PRIVATE CW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(cw_simd_tests PRIVATE cw_simd cw::cw cw::warnings Catch2::Catch2WithMain)
# simd:counts:<level>: the nine counts the dissertation prints, from its five 975061-case grids
# through cw::simd::collision_map at that level (the hidden [full_grid] case; 0.2-0.6 s per level
# in this -O2 build).
foreach(level scalar sse2 avx2 avx512)
  add_test(NAME simd:${level} COMMAND cw_simd_tests)
  set_tests_properties(simd:${level} PROPERTIES ENVIRONMENT "CW_SIMD=${level}")
  add_test(NAME simd:counts:${level} COMMAND cw_simd_tests "[full_grid]")
  set_tests_properties(simd:counts:${level} PROPERTIES ENVIRONMENT "CW_SIMD=${level}")
endforeach()
