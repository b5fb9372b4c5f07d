# Library of the stage (tests call its run() directly) and a thin executable over it.
file(GLOB_RECURSE GW_motion_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(GW_motion_SOURCES)
  add_library(gw_motion STATIC ${GW_motion_SOURCES})
  target_include_directories(gw_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_motion PUBLIC gw_common)
else()
  add_library(gw_motion INTERFACE)
  target_include_directories(gw_motion INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_motion INTERFACE gw_common)
endif()

add_executable(motion main.cpp)
target_link_libraries(motion PRIVATE gw_motion)
# GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's
# complex LU is inlined (system header, not our code).
if(GW_motion_SOURCES AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(gw_motion PRIVATE -Wno-maybe-uninitialized)
endif()
