# The vectorized batch kernels (cw_simd, an object library linked into the Python extension, the
# tests and the bench; not part of the header-only cw::cw). xsimd (Debian libxsimd-dev, header-only)
# is optional but on by default: without it, or off x86-64, cw::simd runs the scalar cw::propagate
# per state. On x86-64 each instruction set's kernels are compiled in their own file with their own
# flags (SSE2 baseline, AVX2 + FMA3, AVX-512F/CD/DQ/BW (Skylake-SP on)), and src/simd/dispatch.cpp picks one at run time.
option(CW_WITH_XSIMD "Vectorize the batch kernels with xsimd when it is found" ON)

set(cw_simd_dir ${PROJECT_SOURCE_DIR}/src/simd)
add_library(cw_simd OBJECT EXCLUDE_FROM_ALL ${cw_simd_dir}/dispatch.cpp ${cw_simd_dir}/linear_mass_batch.cpp
                                      ${cw_simd_dir}/monte_carlo_batch.cpp ${cw_simd_dir}/collision_lanes.cpp
                                      ${cw_simd_dir}/collision_map.cpp)
set_target_properties(cw_simd PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(cw_simd PUBLIC ${cw_simd_dir})
target_link_libraries(cw_simd PUBLIC cw::cw PRIVATE cw::warnings)

set(CW_HAS_XSIMD OFF)
if(CW_WITH_XSIMD)
  find_package(xsimd 8 QUIET)
  if(xsimd_FOUND AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(CW_HAS_XSIMD ON)
  elseif(xsimd_FOUND)
    message(STATUS "cw: xsimd found, but the dispatched kernels are x86-64 only; scalar batch kernels")
  else()
    message(STATUS "cw: xsimd not found (Debian libxsimd-dev); scalar batch kernels")
  endif()
endif()

if(CW_HAS_XSIMD)
  message(STATUS "cw: xsimd ${xsimd_VERSION}: batch kernels for SSE2, AVX2, AVX-512 (run-time choice)")
  target_sources(cw_simd PRIVATE ${cw_simd_dir}/kernels_sse2.cpp ${cw_simd_dir}/kernels_avx2.cpp
                                 ${cw_simd_dir}/kernels_avx512.cpp)
  # -ffp-contract=off: no multiply-add fused behind the kernels' back, so every level gives the bits
  # of the scalar cw::propagate (detail/phase_kernel.hpp).
  set_source_files_properties(${cw_simd_dir}/kernels_sse2.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
  set_source_files_properties(${cw_simd_dir}/kernels_avx2.cpp PROPERTIES
                              COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  # (-Wno-uninitialized: GCC 12 reports its own _mm512_undefined_* in avx512fintrin.h, a known false
  # positive of that compiler's headers.)
  set_source_files_properties(${cw_simd_dir}/kernels_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-mavx2;-mfma;-ffp-contract=off;-Wno-uninitialized")
  # The Monte Carlo block kernel (plain loops the compiler vectorizes: -O3; -fno-math-errno and
  # -fno-trapping-math let it turn sqrt and the lanes' choices into branch-free code; neither
  # changes a result bit; detail/monte_carlo_simd.hpp).
  target_sources(cw_simd PRIVATE ${cw_simd_dir}/monte_carlo_sse2.cpp ${cw_simd_dir}/monte_carlo_avx2.cpp
                                 ${cw_simd_dir}/monte_carlo_avx512.cpp)
  set(cw_mc_flags "-O3;-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
  set(cw_mc_avx2_flags "${cw_mc_flags};-mavx2;-mfma")
  set(cw_mc_avx512_flags "${cw_mc_flags};-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-mavx2;-mfma;-mprefer-vector-width=512;-Wno-uninitialized;-Wno-maybe-uninitialized")
  set_source_files_properties(${cw_simd_dir}/monte_carlo_sse2.cpp PROPERTIES COMPILE_OPTIONS "${cw_mc_flags}")
  set_source_files_properties(${cw_simd_dir}/monte_carlo_avx2.cpp PROPERTIES COMPILE_OPTIONS "${cw_mc_avx2_flags}")
  set_source_files_properties(${cw_simd_dir}/monte_carlo_avx512.cpp PROPERTIES COMPILE_OPTIONS "${cw_mc_avx512_flags}")
  # The Strategy II lanes (detail/collision_lanes.hpp): the Monte Carlo kernel's flags (GCC 12's
  # gather intrinsics trip its own -Wmaybe-uninitialized, as _mm512_undefined_* above).
  target_sources(cw_simd PRIVATE ${cw_simd_dir}/collision_lanes_sse2.cpp ${cw_simd_dir}/collision_lanes_avx2.cpp
                                 ${cw_simd_dir}/collision_lanes_avx512.cpp)
  set_source_files_properties(${cw_simd_dir}/collision_lanes_sse2.cpp PROPERTIES COMPILE_OPTIONS "${cw_mc_flags}")
  set_source_files_properties(${cw_simd_dir}/collision_lanes_avx2.cpp PROPERTIES
                              COMPILE_OPTIONS "${cw_mc_avx2_flags};-Wno-uninitialized;-Wno-maybe-uninitialized")
  set_source_files_properties(${cw_simd_dir}/collision_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS "${cw_mc_avx512_flags}")
  # Its headers only: Debian's xsimd target also asks for an xtl library that is not needed here.
  target_include_directories(cw_simd SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(cw_simd PRIVATE CW_SIMD_X86=1)
else()
  target_compile_definitions(cw_simd PRIVATE CW_SIMD_X86=0)
endif()
