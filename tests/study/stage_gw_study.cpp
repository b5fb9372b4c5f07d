// gw-study --make --keys: the key files the DAG's rules depend on hold exactly what each stage
// reads of the study and are rewritten only when that changes (docs/study.md, "What a change
// reruns"); gw-study --selection states a case's selection and why.
#include "helpers.h"

using namespace gw_study_test;

namespace {
std::string variant(const std::string& dir, const std::string& name, const std::string& from, const std::string& to) {
  std::string s = read(src + "/" + smoke_study);
  for (auto [a, b] : {std::pair<std::string, std::string>{"\"../seastates.toml\"", "\"" + src + "/data/seastates.toml\""},
                      {"\"../ships/cg47.toml\"", "\"" + src + "/data/ships/cg47.toml\""},
                      {from, to}}) {
    const auto at = s.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) s.replace(at, a.size(), b);
  }
  std::ofstream(dir + "/" + name) << s;
  return dir + "/" + name;
}

// Key files under runs whose modification time differs between two snapshots.
std::string changed(const std::map<std::string, std::pair<fs::file_time_type, uintmax_t>>& a,
                    const std::map<std::string, std::pair<fs::file_time_type, uintmax_t>>& b) {
  std::string r;
  for (const auto& [k, v] : b)
    if (k.find("key.") != std::string::npos && (!a.count(k) || a.at(k) != v)) r += k + "\n";
  return r;
}
}  // namespace

TEST(GwStudy, KeyFilesChangeOnlyWithWhatTheyHold) {
  const std::string dir = test_dir("gw_study"), runs = dir + "/runs";
  const std::string gw = quote(bin + "/gw-study");
  auto keys = [&](const std::string& study) {
    return sh(gw + " --study " + quote(study) + " --make --keys " + quote(runs) + " > " + quote(dir + "/cases.mk"));
  };
  const std::string base = variant(dir, "base.toml", "seed = 20030423", "seed = 20030423");
  ASSERT_EQ(keys(base).code, 0);
  const std::string mk = read(dir + "/cases.mk");
  EXPECT_NE(mk.find("CASES := cg47_ss6_h165_u18 cg47_ss7_h165_u18\n"), std::string::npos) << mk;
  EXPECT_NE(mk.find("cg47_ss7_h165_u18_MODEL := nonlinear\n"), std::string::npos) << mk;
  EXPECT_NE(mk.find("cg47_HYDRO_ARGS := --stations 24 --girth 6 --n-omega 12 --omega-min 0.2 --omega-max 2\n"),
            std::string::npos)
      << mk;
  EXPECT_NE(mk.find("DECKFLOW_CASES := selected\n"), std::string::npos) << mk;
  EXPECT_NE(mk.find("DECKFLOW_ARGS := \n"), std::string::npos) << mk;  // deckflow's default grid
  const auto s0 = snapshot(runs);
  ASSERT_EQ(s0.size(), 9u);  // key.hydro + 4 per case
  fs::file_time_type t_old = s0.begin()->second.first;
  // Later writes must be visible as later times: wait past the file system's time resolution.
  while (fs::file_time_type::clock::now() - t_old < std::chrono::milliseconds(20)) {
  }

  // The same study again, and one that differs only in a comment and the report's counts: nothing.
  ASSERT_EQ(keys(base).code, 0);
  const std::string cosmetic = variant(dir, "cosmetic.toml", "ssc423_table4_incidents = [2, 16]",
                                       "ssc423_table4_incidents = [3, 17]   # another comment");
  ASSERT_EQ(keys(cosmetic).code, 0);
  EXPECT_EQ(changed(s0, snapshot(runs)), "");
  // The threshold: the relmotion keys only. The model: the motion keys only, not the linear ones.
  const std::string thr = variant(dir, "thr.toml", "submergence_threshold_per_30min = 5 ", "submergence_threshold_per_30min = 7 ");
  ASSERT_EQ(keys(thr).code, 0);
  EXPECT_EQ(changed(s0, snapshot(runs)), "cg47_ss6_h165_u18/key.relmotion\ncg47_ss7_h165_u18/key.relmotion\n");
  const auto s1 = snapshot(runs);
  const std::string nl = variant(dir, "nl.toml", "motion_model = \"nonlinear\"", "motion_model = \"linear\"");
  ASSERT_EQ(keys(nl).code, 0);
  EXPECT_EQ(changed(s1, snapshot(runs)),
            "cg47_ss6_h165_u18/key.motion\ncg47_ss6_h165_u18/key.relmotion\ncg47_ss7_h165_u18/key.motion\n"
            "cg47_ss7_h165_u18/key.relmotion\n");  // relmotion: back to threshold 5
  const auto s2 = snapshot(runs);
  // The record length: every case's motions; the headings: the ship's hydro key too.
  const std::string dur = variant(dir, "dur.toml", "duration_s = 240", "duration_s = 300");
  ASSERT_EQ(keys(dur).code, 0);
  EXPECT_EQ(changed(s2, snapshot(runs)),
            "cg47_ss6_h165_u18/key.motion\ncg47_ss6_h165_u18/key.motion_linear\ncg47_ss7_h165_u18/key.motion\n"
            "cg47_ss7_h165_u18/key.motion_linear\n");
  // The deck grid: the deckflow keys only (and the motions back to 240 s).
  const auto s3 = snapshot(runs);
  const std::string grid = variant(dir, "grid.toml", "[hydro]", "[deckflow]\ncells = 1500\n\n[hydro]");
  ASSERT_EQ(keys(grid).code, 0);
  EXPECT_NE(read(dir + "/cases.mk").find("DECKFLOW_ARGS := --cells 1500\n"), std::string::npos);
  EXPECT_EQ(changed(s3, snapshot(runs)),
            "cg47_ss6_h165_u18/key.deckflow\ncg47_ss6_h165_u18/key.motion\ncg47_ss6_h165_u18/key.motion_linear\n"
            "cg47_ss7_h165_u18/key.deckflow\ncg47_ss7_h165_u18/key.motion\ncg47_ss7_h165_u18/key.motion_linear\n");
}

TEST(GwStudy, SelectionSaysWhy) {
  // A relmotion file written by relmotion itself from a motion file of the smoke study.
  const std::string dir = test_dir("gw_study_sel"), runs = dir + "/runs";
  Result r = pipeline(runs, "selection CASE=" + unselected_case);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string sel = read(runs + "/" + unselected_case + "/selection.toml");
  EXPECT_NE(sel.find("selected = false\n"), std::string::npos) << sel;
  EXPECT_NE(sel.find("threshold_per_30min = 5\n"), std::string::npos) << sel;
  EXPECT_NE(sel.find("are below the threshold 5\""), std::string::npos) << sel;
  // Not a relmotion file: exit 4 naming the file.
  r = sh(quote(bin + "/gw-study") + " --selection " + quote(runs + "/cases.mk"));
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("cases.mk"), std::string::npos) << r.out;
}
