# Finds Eigen 3.4: the system (Debian libeigen3-dev) first, then the cmeel-eigen wheel that
# pip puts in the build environment (site-packages/cmeel.prefix), so `pip install .` works on a
# machine with only a compiler.
#
# CW_EIGEN_FROM_SYSTEM=OFF skips the system search and accepts only a cmeel.prefix copy (this is
# how tests/packaging/check_fresh_venv.sh simulates a machine without libeigen3-dev).
option(CW_EIGEN_FROM_SYSTEM "Look for Eigen in the system before the cmeel-eigen wheel" ON)

macro(cw_find_eigen)
  if(NOT TARGET Eigen3::Eigen)
    if(CW_EIGEN_FROM_SYSTEM)
      # The system only: CMAKE_PREFIX_PATH (which scikit-build-core points at the build
      # environment's site-packages) is not searched here, so a system Eigen wins.
      find_package(Eigen3 3.4 QUIET NO_MODULE NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
    endif()
    if(NOT Eigen3_FOUND)
      # Every cmeel.prefix directory on the interpreter's sys.path (the wheel installs its files
      # under site-packages/cmeel.prefix; no need to import the cmeel package itself).
      set(cw_cmeel_hints "")
      if(NOT Python_EXECUTABLE)
        find_package(Python 3 COMPONENTS Interpreter QUIET)
      endif()
      if(Python_EXECUTABLE)
        execute_process(
          COMMAND "${Python_EXECUTABLE}" -c
                  "import os, sys; print(';'.join(p for p in (os.path.join(d, 'cmeel.prefix') for d in sys.path if d) if os.path.isdir(p)))"
          OUTPUT_VARIABLE cw_cmeel_hints OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      endif()
      if(CW_EIGEN_FROM_SYSTEM)
        find_package(Eigen3 3.4 NO_MODULE HINTS ${cw_cmeel_hints})
      else()
        find_package(Eigen3 3.4 NO_MODULE NO_DEFAULT_PATH PATHS ${cw_cmeel_hints})
      endif()
      if(NOT Eigen3_FOUND)
        message(FATAL_ERROR
          "cw: Eigen 3.4 not found. Install it (Debian: apt-get install libeigen3-dev), or "
          "`pip install cmeel-eigen` into the Python at '${Python_EXECUTABLE}', or pass "
          "-DEigen3_DIR=<dir with Eigen3Config.cmake>.")
      endif()
    endif()
    message(STATUS "cw: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
  endif()
endmacro()
