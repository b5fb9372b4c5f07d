// gw::cfg: range checks, unknown keys with their line, resolved echo.
#include <gtest/gtest.h>

#include "gw/config.h"
#include "gw/errors.h"

using gw::cfg::CaseFile;

TEST(Config, ReadsValuesAndEchoesDefaults) {
  auto c = CaseFile::parse("draft_m = 4.61\n[sea]\nhs_ft = 24.6\nname = \"SS7\"\n", "ship.toml");
  auto r = c.root();
  EXPECT_DOUBLE_EQ(r.number("draft_m", 0.0, 50.0, "m"), 4.61);
  auto sea = r.table("sea");
  EXPECT_DOUBLE_EQ(sea.number("hs_ft", 0.0, 200.0, "ft"), 24.6);
  EXPECT_EQ(sea.string("name"), "SS7");
  EXPECT_DOUBLE_EQ(sea.number_or("gamma", 3.3, 1.0, 10.0, "1"), 3.3);
  EXPECT_NO_THROW(c.check_unknown());
  std::string echo = c.resolved();
  EXPECT_NE(echo.find("draft_m = 4.61"), std::string::npos);
  EXPECT_NE(echo.find("sea.gamma = 3.3  # default"), std::string::npos);
}

TEST(Config, UnknownKeyNamesFileLineAndKnownKeys) {
  auto c = CaseFile::parse("draft_m = 4.61\ndraftt_m = 5\n", "ship.toml");
  c.root().number("draft_m", 0.0, 50.0, "m");
  try {
    c.check_unknown();
    FAIL() << "unknown key accepted";
  } catch (const gw::BadInput& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("ship.toml:2:"), std::string::npos) << m;
    EXPECT_NE(m.find("draftt_m"), std::string::npos) << m;
    EXPECT_NE(m.find("draft_m"), std::string::npos) << m;
    EXPECT_EQ(e.code(), gw::Exit::bad_input);
  }
}

TEST(Config, UnknownKeyInNestedArrayOfTables) {
  auto c = CaseFile::parse("[[wall]]\nheight_m = 1\n[[wall]]\nheigth_m = 1\n", "d.toml");
  for (auto& w : c.root().tables("wall")) w.number_or("height_m", 1.0, 0.0, 10.0, "m");
  EXPECT_THROW(c.check_unknown(), gw::BadInput);
}

TEST(Config, OutOfRangeNamesUnit) {
  auto c = CaseFile::parse("draft_m = -1.0\n", "ship.toml");
  try {
    c.root().number("draft_m", 0.0, 50.0, "m");
    FAIL();
  } catch (const gw::BadInput& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("draft_m"), std::string::npos);
    EXPECT_NE(m.find("[0, 50] m"), std::string::npos) << m;
  }
}

TEST(Config, MissingAndWrongType) {
  auto c = CaseFile::parse("speed_kn = \"fast\"\n", "case.toml");
  EXPECT_THROW(c.root().number("speed_kn", 0, 40, "kn"), gw::BadInput);
  EXPECT_THROW(c.root().number("heading_deg", 0, 360, "deg"), gw::BadInput);
  EXPECT_THROW(c.root().choice("speed_kn", {"slow", "medium"}), gw::BadInput);
}

TEST(Config, SyntaxErrorNamesLine) {
  try {
    CaseFile::parse("a = 1\nb = = 2\n", "bad.toml");
    FAIL();
  } catch (const gw::BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:2:"), std::string::npos) << e.what();
  }
}
