# Finds SUNDIALS >= 6 (CVODE, serial N_Vector) for the compiled reference integrator cw::reference.
# Sets CW_HAS_CVODE; when SUNDIALS cannot be used, one status line says why.
#
# src/ links SUNDIALS statically (no runtime libsundials dependency in the extension), so a
# SUNDIALS built without its static libraries cannot be used either.

macro(cw_find_sundials)
  set(CW_HAS_CVODE OFF)
  if(NOT CW_WITH_CVODE)
    message(STATUS "cw: CW_WITH_CVODE=OFF; the reference integrator is not built")
  else()
    find_package(SUNDIALS 6 QUIET COMPONENTS cvode nvecserial)
    set(cw_sundials_why "")
    if(NOT SUNDIALS_FOUND)
      if(CMAKE_DISABLE_FIND_PACKAGE_SUNDIALS)
        set(cw_sundials_why "CMAKE_DISABLE_FIND_PACKAGE_SUNDIALS is set")
      elseif(SUNDIALS_NOT_FOUND_MESSAGE)
        # The config file was found but refused (e.g. Debian's SUNDIALSConfig.cmake requires
        # OpenMP, which clang has only with libomp-dev).
        set(cw_sundials_why "${SUNDIALS_NOT_FOUND_MESSAGE}")
        if(SUNDIALS_NOT_FOUND_MESSAGE MATCHES "OpenMP")
          string(APPEND cw_sundials_why
            " (${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} has no usable OpenMP: "
            "install its OpenMP runtime, e.g. Debian's libomp-dev for clang, or build with g++)")
        endif()
      elseif(SUNDIALS_DIR)
        string(CONCAT cw_sundials_why "SUNDIALS at ${SUNDIALS_DIR} is not version 6 or newer "
                            "with the cvode and nvecserial components")
      else()
        string(CONCAT cw_sundials_why "no SUNDIALSConfig.cmake found (Debian: apt-get install "
                            "libsundials-dev; or pass -DSUNDIALS_DIR=<dir>)")
      endif()
    else()
      set(cw_sundials_missing "")
      foreach(cw_lib cvode_static nvecserial_static sunmatrixdense_static)
        if(NOT TARGET SUNDIALS::${cw_lib})
          list(APPEND cw_sundials_missing SUNDIALS::${cw_lib})
        endif()
      endforeach()
      if(cw_sundials_missing)
        string(REPLACE ";" ", " cw_sundials_missing "${cw_sundials_missing}")
        string(CONCAT cw_sundials_why "SUNDIALS ${SUNDIALS_VERSION} at ${SUNDIALS_DIR} has no static "
                            "libraries (${cw_sundials_missing}); cw links them statically")
      else()
        set(CW_HAS_CVODE ON)
        message(STATUS "cw: SUNDIALS ${SUNDIALS_VERSION} from ${SUNDIALS_DIR}")
      endif()
    endif()
    if(NOT CW_HAS_CVODE)
      message(STATUS "cw: the CVODE reference integrator is not built: ${cw_sundials_why}")
    endif()
  endif()
endmacro()
