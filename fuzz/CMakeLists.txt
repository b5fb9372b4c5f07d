# libFuzzer targets (docs/hardening.md): configured only with -DGW_FUZZ=ON and clang, which
# the top-level CMakeLists turns into -fsanitize=fuzzer-no-link,address,undefined on every
# library; the targets add libFuzzer's main. `make fuzz` builds and runs them.
# gw_fuzz_target(NAME SOURCE LIBS... [DEFS defs...])
function(gw_fuzz_target name src)
  cmake_parse_arguments(F "" "" "LIBS;DEFS" ${ARGN})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE GW_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ${F_DEFS})
  add_dependencies(fuzzers ${name})
endfunction()
add_custom_target(fuzzers)
set(h5_libs gw_motion gw_relmotion gw_deckflow gw_loads)
gw_fuzz_target(fuzz_toml fuzz_toml.cpp LIBS gw_deckflow gw_structcheck)
gw_fuzz_target(fuzz_gdf fuzz_mesh.cpp LIBS gw_common DEFS GW_FUZZ_MESH_EXT=".gdf")
gw_fuzz_target(fuzz_stl fuzz_mesh.cpp LIBS gw_common DEFS GW_FUZZ_MESH_EXT=".stl")
gw_fuzz_target(fuzz_h5 fuzz_h5.cpp LIBS ${h5_libs})
gw_fuzz_target(fuzz_h5_raw fuzz_h5_raw.cpp LIBS ${h5_libs})
