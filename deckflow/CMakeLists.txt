# Library of the stage (tests call its run() directly) and a thin executable over it.
file(GLOB_RECURSE GW_deckflow_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(GW_deckflow_SOURCES)
  add_library(gw_deckflow STATIC ${GW_deckflow_SOURCES})
  target_include_directories(gw_deckflow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_deckflow PUBLIC gw_common)
else()
  add_library(gw_deckflow INTERFACE)
  target_include_directories(gw_deckflow INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_deckflow INTERFACE gw_common)
endif()

add_executable(deckflow main.cpp)
target_link_libraries(deckflow PRIVATE gw_deckflow)
