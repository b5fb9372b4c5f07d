file(GLOB_RECURSE GW_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gw_common STATIC ${GW_COMMON_SOURCES} ${CMAKE_BINARY_DIR}/generated/gw_version.cpp)
add_dependencies(gw_common gw_version_gen)
target_include_directories(gw_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_compile_definitions(gw_common PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(gw_common PUBLIC Eigen3::Eigen ${HDF5_LIBRARIES} CLI11::CLI11 fmt::fmt spdlog::spdlog
                      tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)

add_executable(gw-schema-doc tools/schema_doc.cpp)
target_link_libraries(gw-schema-doc PRIVATE gw_common)

add_executable(gw-study tools/study_cases.cpp)
target_link_libraries(gw-study PRIVATE gw_common)
