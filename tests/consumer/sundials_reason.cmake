# cmake -DSOURCE=<cw> -DBINARY=<dir> -DCXX=<compiler> -P sundials_reason.cmake: configure cw with
# another compiler and check what it says about SUNDIALS. With clang and no OpenMP runtime,
# Debian's SUNDIALSConfig.cmake refuses to load; the message must give that reason, not blame
# static libraries.
file(REMOVE_RECURSE ${BINARY})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -DCMAKE_CXX_COMPILER=${CXX}
                        -DCW_BUILD_TESTS=OFF -DCW_INSTALL=OFF
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configure with ${CXX} failed:\n${out}\n${err}")
endif()
string(REGEX MATCH "cw: (SUNDIALS [^\n]* from|the CVODE reference integrator is not built:)[^\n]*"
       line "${out}")
if(NOT line)
  message(FATAL_ERROR "no SUNDIALS status line from cw:\n${out}")
endif()
message(STATUS "${CXX}: ${line}")
if(line MATCHES "not built" AND NOT line MATCHES "OpenMP|CMAKE_DISABLE_FIND_PACKAGE|SUNDIALSConfig")
  # Any other reason is fine only if the static libraries really are missing.
  if(NOT line MATCHES "has no static libraries")
    message(FATAL_ERROR "unexpected reason: ${line}")
  endif()
endif()
