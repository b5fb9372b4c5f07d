// libFuzzer target for the TOML case-file readers with their validation (toml_readers.h). The
// first byte picks the reader, the rest is the file. Seeds: every shipped .toml, each prefixed
// with its reader's byte (scripts/fuzz-corpus.sh).
#include "fuzz_common.h"
#include "toml_readers.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  gw::fuzz::quiet();
  (void)gw::fuzz::shipped_seastates();
  gw::fuzz::section_neighbours(gw::fuzz::scratch());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const auto& r = gw::fuzz::toml_readers[data[0] % gw::fuzz::n_toml_readers];
  const auto path = gw::fuzz::write_file(r.file, data + 1, size - 1);
  gw::fuzz::expect_clean(r.file, [&] { r.read(path); });
  return 0;
}
