# Library of the stage (tests call its run() directly) and a thin executable over it.
file(GLOB_RECURSE GW_loads_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(GW_loads_SOURCES)
  add_library(gw_loads STATIC ${GW_loads_SOURCES})
  target_include_directories(gw_loads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_loads PUBLIC gw_common)
else()
  add_library(gw_loads INTERFACE)
  target_include_directories(gw_loads INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_loads INTERFACE gw_common)
endif()

add_executable(loads main.cpp)
target_link_libraries(loads PRIVATE gw_loads)
