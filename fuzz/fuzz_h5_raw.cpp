// libFuzzer target for the HDF5 readers on raw bytes: the input is a whole file (seeds: small
// handoff files of every type, fuzz/make_corpus.sh), given to every typed reader in turn; each
// checks the schema attribute first, so the one the file claims to be reads it in depth.
// Mutations reach the HDF5 library's own parser (superblock, object headers, B-trees), which
// is not instrumented here; a crash inside libhdf5 is reported as such (docs/hardening.md).
#include <hdf5.h>

#include "h5_readers.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  gw::fuzz::quiet();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string name = "input.h5";
  const auto path = gw::fuzz::write_file(name, data, size);
  for (const auto& r : gw::fuzz::h5_readers) gw::fuzz::expect_clean(name, [&] { r.read(path); });
  return 0;
}
