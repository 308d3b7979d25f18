# The cwpy._core extension: every bindings/*.cpp, over cw::cw (+ cw::reference when CVODE is built).
#
# pybind11 comes from the build environment under `pip install .` (the PyPI wheel, listed in
# pyproject.toml's build-system.requires) or from the system (Debian pybind11-dev) in a plain CMake
# build. The top-level CMakeLists.txt has already found Python (Interpreter + Development.Module),
# so pybind11 uses that same interpreter (its FindPython mode).
find_package(pybind11 2.10 CONFIG REQUIRED)
message(STATUS "cw: pybind11 ${pybind11_VERSION} from ${pybind11_DIR}")

file(GLOB cw_binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_core ${cw_binding_sources})
target_link_libraries(_core PRIVATE cw::cw cw_simd cw_warnings)
if(TARGET cw::reference)
  target_link_libraries(_core PRIVATE cw::reference)
  target_compile_definitions(_core PRIVATE CW_HAS_CVODE=1)
else()
  target_compile_definitions(_core PRIVATE CW_HAS_CVODE=0)
endif()

if(SKBUILD)
  # scikit-build-core: into the wheel's cwpy/ package, beside python/cwpy/*.py.
  install(TARGETS _core LIBRARY DESTINATION cwpy COMPONENT python)
else()
  # Plain CMake build (-DCW_BUILD_PYTHON=ON): build the module into ${CMAKE_BINARY_DIR}/python/cwpy
  # next to symlinks to the pure-Python sources, so PYTHONPATH=${CMAKE_BINARY_DIR}/python imports
  # the build tree.
  set(cw_py_build_dir ${CMAKE_BINARY_DIR}/python/cwpy)
  set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${cw_py_build_dir})
  # Subpackages (cwpy/cli/) included: one link per file, their directories created; the stub and
  # py.typed too, so type checkers see the build tree as they see an installed wheel; and the
  # package data (cwpy/data/: the sample conjunction message of `cwpy cam`).
  file(GLOB_RECURSE cw_py_sources CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/python/cwpy
       ${PROJECT_SOURCE_DIR}/python/cwpy/*.py ${PROJECT_SOURCE_DIR}/python/cwpy/*.pyi
       ${PROJECT_SOURCE_DIR}/python/cwpy/py.typed ${PROJECT_SOURCE_DIR}/python/cwpy/data/*)
  file(MAKE_DIRECTORY ${cw_py_build_dir})
  foreach(cw_py ${cw_py_sources})
    get_filename_component(cw_py_dir ${cw_py} DIRECTORY)
    file(MAKE_DIRECTORY ${cw_py_build_dir}/${cw_py_dir})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/python/cwpy/${cw_py} ${cw_py_build_dir}/${cw_py} SYMBOLIC)
  endforeach()
  install(TARGETS _core LIBRARY DESTINATION cwpy COMPONENT python)
endif()
