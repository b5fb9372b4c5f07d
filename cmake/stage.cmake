# gw_add_stage(NAME): library gw_NAME from NAME/src/*.cpp (tests call its run()) and the thin
# executable NAME from NAME/main.cpp.
function(gw_add_stage name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(gw_${name} STATIC ${sources})
  target_include_directories(gw_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gw_${name} PUBLIC gw_common)
  add_executable(${name} main.cpp)
  target_link_libraries(${name} PRIVATE gw_${name})
endfunction()
