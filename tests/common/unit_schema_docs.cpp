// docs/file-formats.md must be what the registry generates (rebuild: make docs).
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "gw/schema.h"

TEST(Schema, DocsUpToDate) {
  std::ifstream in(std::string(GW_SOURCE_DIR) + "/docs/file-formats.md");
  ASSERT_TRUE(in) << "docs/file-formats.md missing; run `make docs`";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == gw::schema::render_markdown())
      << "docs/file-formats.md differs from the schema registry; run `make docs`";
}

TEST(Schema, NamesUniqueAndDatasetsDocumented) {
  std::set<std::string> names;
  for (const auto& s : gw::schema::all()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_GE(s.version, 1);
    EXPECT_FALSE(s.make_target.empty()) << s.name;
    std::set<std::string> paths;
    for (const auto& d : s.datasets) {
      EXPECT_TRUE(paths.insert(d.path).second) << s.name << " " << d.path;
      EXPECT_FALSE(d.units.empty()) << d.path;
      EXPECT_FALSE(d.dims.empty()) << d.path;
      EXPECT_FALSE(d.frame.empty()) << d.path;
      EXPECT_FALSE(d.description.empty()) << d.path;
      EXPECT_TRUE(d.type == "f64" || d.type == "f32" || d.type == "i32" || d.type == "i64" || d.type == "u8" ||
                  d.type == "str")
          << d.path;
    }
  }
}
