# Finds Eigen 3.4: the system (Debian libeigen3-dev) first, then the cmeel-eigen wheel that
# pip puts in the build environment (site-packages/cmeel.prefix), so `pip install .` works on a
# machine with only a compiler.
macro(cw_find_eigen)
  if(NOT TARGET Eigen3::Eigen)
    find_package(Eigen3 3.4 QUIET NO_MODULE NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
    if(NOT Eigen3_FOUND)
      set(cw_cmeel_hints "")
      find_package(Python COMPONENTS Interpreter QUIET)
      if(Python_EXECUTABLE)
        execute_process(
          COMMAND "${Python_EXECUTABLE}" -c
                  "import cmeel, os; print(os.path.join(cmeel.__path__[0], '..', 'cmeel.prefix'))"
          OUTPUT_VARIABLE cw_cmeel_prefix OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        if(cw_cmeel_prefix)
          list(APPEND cw_cmeel_hints "${cw_cmeel_prefix}")
        endif()
      endif()
      find_package(Eigen3 3.4 REQUIRED NO_MODULE HINTS ${cw_cmeel_hints})
    endif()
    message(STATUS "cw: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
  endif()
endmacro()
