gw_add_stage(motion)
# GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's
# complex LU is inlined (system header, not our code).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(gw_motion PRIVATE -Wno-maybe-uninitialized)
endif()
