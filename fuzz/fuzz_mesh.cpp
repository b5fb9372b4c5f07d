// libFuzzer target for the mesh readers, built twice: fuzz_gdf with GW_FUZZ_MESH_EXT=".gdf" and
// fuzz_stl with ".stl". The input is the mesh file; mesh_reader.h says what is done with it.
#include "fuzz_common.h"
#include "mesh_reader.h"

#ifndef GW_FUZZ_MESH_EXT
#error "define GW_FUZZ_MESH_EXT (\".gdf\" or \".stl\")"
#endif

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  gw::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string name = std::string("hull") + GW_FUZZ_MESH_EXT;
  const auto path = gw::fuzz::write_file(name, data, size);
  gw::fuzz::expect_clean(name, [&] { gw::fuzz::read_user_mesh(path); });
  return 0;
}
