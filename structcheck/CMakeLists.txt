# Library of the stage (tests call its run() directly) and a thin executable over it.
file(GLOB_RECURSE GW_structcheck_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(GW_structcheck_SOURCES)
  add_library(gw_structcheck STATIC ${GW_structcheck_SOURCES})
  target_include_directories(gw_structcheck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_structcheck PUBLIC gw_common)
else()
  add_library(gw_structcheck INTERFACE)
  target_include_directories(gw_structcheck INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_structcheck INTERFACE gw_common)
endif()

add_executable(structcheck main.cpp)
target_link_libraries(structcheck PRIVATE gw_structcheck)
