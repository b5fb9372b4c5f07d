// Every input the fuzz targets (fuzz/, docs/hardening.md) found a bug with, kept in
// tests/data/fuzz/<reader>/ and fed to the same reader code the target runs (fuzz/*_readers.h,
// fuzz/mesh_reader.h). Each must be read or rejected with gw::BadFile / gw::BadInput naming the
// file; under the sanitizer build (GW_SANITIZE) any memory error or undefined behaviour on the
// way aborts the test. Adding a case is adding a file.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>

#include "../../fuzz/h5_readers.h"
#include "../../fuzz/mesh_reader.h"
#include "../../fuzz/toml_readers.h"

namespace fs = std::filesystem;

namespace {

std::map<std::string, std::function<void(const fs::path&)>> readers() {
  std::map<std::string, std::function<void(const fs::path&)>> r;
  r["gdf"] = r["stl"] = gw::fuzz::read_user_mesh;
  for (const auto& t : gw::fuzz::toml_readers) r[std::string("toml_") + t.kind] = t.read;
  for (const auto& h : gw::fuzz::h5_readers) r[std::string("h5_") + h.key] = h.read;
  return r;
}

}  // namespace

TEST(FuzzRegressions, EveryCaseIsReadOrRejectedCleanly) {
  const fs::path root = fs::path(GW_SOURCE_DIR) / "tests" / "data" / "fuzz";
  const fs::path work = fs::path(GW_BINARY_DIR) / "test-tmp" / "fuzz_regressions";
  fs::create_directories(work);
  gw::fuzz::section_neighbours(work);
  const auto rd = readers();
  int cases = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    const std::string kind = dir.path().filename().string();
    auto it = rd.find(kind);
    ASSERT_NE(it, rd.end()) << "tests/data/fuzz/" << kind << ": no reader of that name";
    for (const auto& f : fs::directory_iterator(dir.path())) {
      // Under the reader's own file name (a mesh by its extension, a section beside its neighbours).
      std::string name = f.path().filename().string();
      for (const auto& t : gw::fuzz::toml_readers)
        if (kind == std::string("toml_") + t.kind) name = t.file;
      const fs::path p = work / name;
      fs::copy_file(f.path(), p, fs::copy_options::overwrite_existing);
      SCOPED_TRACE(f.path().string());
      ++cases;
      try {
        it->second(p);
      } catch (const gw::Error& e) {
        EXPECT_TRUE(e.code() == gw::Exit::bad_file || e.code() == gw::Exit::bad_input) << e.what();
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "escaped std::exception: " << e.what();
      }
      fs::remove(p);
    }
  }
  EXPECT_GT(cases, 0);
}
