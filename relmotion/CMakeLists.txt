# Library of the stage (tests call its run() directly) and a thin executable over it.
file(GLOB_RECURSE GW_relmotion_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(GW_relmotion_SOURCES)
  add_library(gw_relmotion STATIC ${GW_relmotion_SOURCES})
  target_include_directories(gw_relmotion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_relmotion PUBLIC gw_common)
else()
  add_library(gw_relmotion INTERFACE)
  target_include_directories(gw_relmotion INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_relmotion INTERFACE gw_common)
endif()

add_executable(relmotion main.cpp)
target_link_libraries(relmotion PRIVATE gw_relmotion)
