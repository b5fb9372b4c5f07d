// Loaders of data/seastates.toml and data/study.toml: the shipped files against SSC-423
// Tables 2-4, the expansion into named cases, and bad input (one clear BadInput each).
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "gw/errors.h"
#include "gw/study.h"
#include "gw/units.h"

namespace {
const std::filesystem::path data = std::filesystem::path(GW_SOURCE_DIR) / "data";

std::string good_study(const std::string& replace_from = "", const std::string& replace_to = "") {
  std::string s = R"(seastates_file = "seastates.toml"
speeds_kn = [10, 15, 18]
headings_deg = [150, 165, 180]
duration_s = 1800
time_step_s = 0.17
submergence_threshold_per_30min = 10
seed = 7
[synthesis]
spectrum = "bretschneider"
[[ship]]
name = "cg47"
file = "ships/cg47.toml"
sea_states = [6, 7]
)";
  if (!replace_from.empty()) {
    const auto at = s.find(replace_from);
    EXPECT_NE(at, std::string::npos) << replace_from;
    s.replace(at, replace_from.size(), replace_to);
  }
  return s;
}

// Expects BadInput whose message names the field and says what was expected.
void expect_bad(const std::function<void()>& f, const std::string& field, const std::string& expected) {
  try {
    f();
    ADD_FAILURE() << "no error for " << field;
  } catch (const gw::BadInput& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(field), std::string::npos) << m;
    EXPECT_NE(m.find(expected), std::string::npos) << m;
    EXPECT_EQ(e.code(), gw::Exit::bad_input);
  }
}
}  // namespace

// SSC-423 Table 3: SS5 10.7 ft / 10 s, SS6 16.4 ft / 12 s, SS7 24.6 ft / 15 s, SS8 37.7 ft / 17 s.
TEST(SeaStates, ShippedFileIsTable3) {
  const auto t = gw::load_seastates(data / "seastates.toml");
  ASSERT_EQ(t.states.size(), 4u);
  const double hs_ft[] = {10.7, 16.4, 24.6, 37.7}, tp[] = {10, 12, 15, 17};
  for (int i = 0; i < 4; ++i) {
    const auto* d = t.find(5 + i);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->hs_ft, hs_ft[i]);
    EXPECT_DOUBLE_EQ(d->hs_m, hs_ft[i] * 0.3048);
    EXPECT_EQ(d->modal_period_s, tp[i]);
  }
  EXPECT_EQ(t.find(4), nullptr);
  EXPECT_NE(t.resolved.find("hs_ft = 24.6"), std::string::npos);
}

// SSC-423 §3.2 and Table 4: 18 conditions per ship, 54 cases, 30 min at 0.17 s = 10,588 steps.
TEST(Study, ShippedMatrix) {
  const auto st = gw::load_study(data / "study.toml");
  const auto tab = gw::load_seastates(st.seastates_file);
  const auto cases = gw::expand_study(st, tab);
  ASSERT_EQ(cases.size(), 54u);
  std::set<std::string> names;
  int per_ship[3] = {0, 0, 0};
  for (const auto& c : cases) {
    names.insert(c.name);
    EXPECT_EQ(c.n_steps, 10588);
    EXPECT_EQ(c.threshold_per_30min, 10);
    if (c.ship == "uscg378") {
      ++per_ship[0];
      EXPECT_TRUE(c.sea_state == 6 || c.sea_state == 7);
    }
    if (c.ship == "cg47") {
      ++per_ship[1];
      EXPECT_TRUE(c.sea_state == 6 || c.sea_state == 7);
    }
    if (c.ship == "container") {
      ++per_ship[2];
      EXPECT_TRUE(c.sea_state == 7 || c.sea_state == 8);
    }
    EXPECT_EQ(c.ship_file, data / "ships" / (c.ship + ".toml"));
  }
  EXPECT_EQ(names.size(), 54u);
  EXPECT_EQ(per_ship[0], 18);
  EXPECT_EQ(per_ship[1], 18);
  EXPECT_EQ(per_ship[2], 18);
  // A named case carries the converted values and a seed shared by its sea state.
  const gw::StudyCase* c = nullptr;
  const gw::StudyCase* other = nullptr;
  for (const auto& k : cases) {
    if (k.name == "cg47_ss7_h150_u18") c = &k;
    if (k.name == "uscg378_ss7_h180_u10") other = &k;
  }
  ASSERT_NE(c, nullptr);
  ASSERT_NE(other, nullptr);
  EXPECT_DOUBLE_EQ(c->speed_ms, 18 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(c->heading_rad, 150 * gw::units::pi / 180);
  EXPECT_DOUBLE_EQ(c->hs_m, 24.6 * 0.3048);
  EXPECT_EQ(c->modal_period_s, 15);
  EXPECT_EQ(c->seed, other->seed);
  // SSC-423 Table 4: CG47, 150 deg, 18 kn, SS7 had 44 incidents; USCG 378, 180 deg, 10 kn, SS7: 9.
  EXPECT_EQ(c->published_incidents, 44);
  EXPECT_EQ(other->published_incidents, 9);
  int selected_in_report = 0;
  for (const auto& k : cases) selected_in_report += k.published_incidents >= 10;
  EXPECT_EQ(selected_in_report, 18);  // Table 4 counts >= 10: exactly the 18 rows of Table 5
  EXPECT_EQ(c->sea.seed, c->seed);
  EXPECT_EQ(c->sea.speed_ms, c->speed_ms);
  EXPECT_LT(c->seed, uint64_t{1} << 53);
  // Expansion is deterministic.
  const auto again = gw::expand_study(gw::load_study(data / "study.toml"), tab);
  for (size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(again[i].name, cases[i].name);
    EXPECT_EQ(again[i].seed, cases[i].seed);
  }
}

TEST(Study, CaseNames) {
  EXPECT_EQ(gw::case_name("cg47", 7, 150, 18), "cg47_ss7_h150_u18");
  EXPECT_EQ(gw::case_name("container", 8, 157.5, 12.5), "container_ss8_h157p5_u12p5");
}

TEST(Study, PerCaseSeedsDiffer) {
  const auto tab = gw::load_seastates(data / "seastates.toml");
  const auto cases = gw::expand_study(gw::parse_study(good_study("seed = 7", "seed = 7\nseed_mode = \"case\""), "t.toml"), tab);
  std::set<uint64_t> seeds;
  for (const auto& c : cases) seeds.insert(c.seed);
  EXPECT_EQ(seeds.size(), cases.size());
}

TEST(BadInput, SeaStates) {
  const std::string ok = "[[sea_state]]\nnumber = 7\nhs_ft = 24.6\nmodal_period_s = 15\n";
  EXPECT_NO_THROW(gw::parse_seastates(ok, "s.toml"));
  expect_bad([&] { gw::parse_seastates("[[sea_state]]\nnumber = 7\nhs_ft = 0\nmodal_period_s = 15\n", "s.toml"); },
             "sea_state[0].hs_ft", "expected a number > 0 and <= 200 ft");
  expect_bad([&] { gw::parse_seastates("[[sea_state]]\nnumber = 7\nhs_ft = -3\nmodal_period_s = 15\n", "s.toml"); },
             "hs_ft", "> 0");
  expect_bad([&] { gw::parse_seastates("[[sea_state]]\nnumber = 7\nhs_fft = 24.6\nmodal_period_s = 15\n", "s.toml"); },
             "hs_ft", "missing");
  expect_bad([&] { gw::parse_seastates(ok + "\nmodal_periode_s = 3\n", "s.toml"); }, "modal_periode_s",
             "unknown key");
  expect_bad([&] { gw::parse_seastates("[[sea_state]]\nnumber = 7\nhs_ft = 24.6\nmodal_period_s = 0\n", "s.toml"); },
             "modal_period_s", "> 0");
  expect_bad([&] { gw::parse_seastates(ok + ok, "s.toml"); }, "number", "defined twice");
  // The error names the file and line.
  try {
    gw::parse_seastates("[[sea_state]]\nnumber = 7\nhs_ft = 0\nmodal_period_s = 15\n", "s.toml");
  } catch (const gw::BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml:3"), std::string::npos) << e.what();
  }
}

TEST(BadInput, Study) {
  EXPECT_NO_THROW(gw::parse_study(good_study(), "t.toml"));
  expect_bad([&] { gw::parse_study(good_study("[150, 165, 180]", "[150, 360]"), "t.toml"); }, "headings_deg",
             "[0, 360) deg");
  expect_bad([&] { gw::parse_study(good_study("[150, 165, 180]", "[-10, 180]"), "t.toml"); }, "headings_deg",
             "[0, 360) deg");
  expect_bad([&] { gw::parse_study(good_study("speeds_kn", "speed_kn"), "t.toml"); }, "speeds_kn", "missing");
  expect_bad([&] { gw::parse_study(good_study("seed = 7", "seed = 7\nsead_mode = \"case\""), "t.toml"); },
             "sead_mode", "unknown key");
  expect_bad([&] { gw::parse_study(good_study("spectrum = \"bretschneider\"", "spectrum = \"pm\""), "t.toml"); },
             "synthesis.spectrum", "not one of: bretschneider, jonswap");
  expect_bad([&] { gw::parse_study(good_study("spectrum = \"bretschneider\"", "jonswap_gamma = 2"), "t.toml"); },
             "synthesis.jonswap_gamma", "only allowed with spectrum");
  expect_bad([&] { gw::parse_study(good_study("time_step_s = 0.17", "time_step_s = 0"), "t.toml"); },
             "time_step_s", "> 0");
  expect_bad([&] { gw::parse_study(good_study("name = \"cg47\"", "name = \"CG-47\""), "t.toml"); }, "ship[0].name",
             "lower-case");
  expect_bad([&] { gw::parse_study(good_study("sea_states = [6, 7]", "sea_states = [6, 7]\nssc423_table4_incidents = [1, 2]"), "t.toml"); },
             "ssc423_table4_incidents", "expected 18");
  // A sea state missing from the table is reported at expansion, naming the study file.
  const auto st = gw::parse_study(good_study("[6, 7]", "[6, 9]"), "t.toml");
  const auto tab = gw::parse_seastates("[[sea_state]]\nnumber = 6\nhs_ft = 16.4\nmodal_period_s = 12\n", "s.toml");
  expect_bad([&] { gw::expand_study(st, tab); }, "t.toml", "sea state 9 is not defined");
}

// The pipeline's keys (docs/study.md): motion_model (study-wide, a ship may set its own),
// deckflow_cases, the [hydro] and [deckflow] resolutions; defaults as documented.
TEST(Study, PipelineKeys) {
  const auto d = gw::parse_study(good_study(), "t.toml");
  EXPECT_EQ(d.motion_model, gw::MotionModel::nonlinear);  // issue 10: the time-domain solver by default
  EXPECT_EQ(d.deckflow_cases, gw::DeckflowCases::selected);
  EXPECT_FALSE(d.hydro.any());
  const auto s = gw::parse_study(
      good_study("seed = 7", "seed = 7\nmotion_model = \"linear\"\ndeckflow_cases = \"all\"\n") +
          "motion_model = \"nonlinear\"\n[[ship]]\nname = \"uscg378\"\nfile = \"ships/uscg378.toml\"\nsea_states = [6]\n"
          "[hydro]\nstations = 32\ngirth = 8\nn_omega = 16\nomega_min_rad_s = 0.2\nomega_max_rad_s = 2.0\n"
          "[deckflow]\ncells = 1500\n",
      "t.toml");
  EXPECT_EQ(d.deckflow.cells, 0);  // deckflow's own default
  EXPECT_EQ(s.deckflow.cells, 1500);
  EXPECT_EQ(s.motion_model, gw::MotionModel::linear);
  EXPECT_EQ(s.deckflow_cases, gw::DeckflowCases::all);
  ASSERT_EQ(s.ships.size(), 2u);
  EXPECT_EQ(s.ships[0].motion_model, gw::MotionModel::nonlinear);  // its own
  EXPECT_EQ(s.ships[1].motion_model, gw::MotionModel::linear);     // the study's
  EXPECT_EQ(s.hydro.stations, 32);
  EXPECT_EQ(s.hydro.n_omega, 16);
  EXPECT_DOUBLE_EQ(s.hydro.omega_max_rad_s, 2.0);
  const auto tab = gw::load_seastates(data / "seastates.toml");
  for (const auto& c : gw::expand_study(s, tab))
    EXPECT_EQ(c.motion_model, c.ship == "cg47" ? gw::MotionModel::nonlinear : gw::MotionModel::linear) << c.name;
  // The shipped study runs `motion run` (issue 10); the smoke study too.
  EXPECT_EQ(gw::load_study(data / "study.toml").motion_model, gw::MotionModel::nonlinear);
  EXPECT_EQ(gw::load_study(data / "smoke" / "study.toml").motion_model, gw::MotionModel::nonlinear);

  expect_bad([&] { gw::parse_study(good_study("seed = 7", "seed = 7\nmotion_model = \"lamp\""), "t.toml"); },
             "motion_model", "not one of: nonlinear, linear");
  expect_bad([&] { gw::parse_study(good_study("seed = 7", "seed = 7\ndeckflow_cases = \"some\""), "t.toml"); },
             "deckflow_cases", "not one of: selected, all");
  expect_bad([&] { gw::parse_study(good_study() + "[hydro]\nn_omega = 16\n", "t.toml"); }, "hydro.n_omega",
             "given together");
  expect_bad([&] {
    gw::parse_study(good_study() + "[hydro]\nn_omega = 4\nomega_min_rad_s = 2\nomega_max_rad_s = 1\n", "t.toml");
  }, "hydro.omega_max_rad_s", "above omega_min_rad_s");
  expect_bad([&] { gw::parse_study(good_study() + "[hydro]\nstations = 2\n", "t.toml"); }, "hydro.stations", "");
  expect_bad([&] { gw::parse_study(good_study() + "[deckflow]\ncells = 8\n", "t.toml"); }, "deckflow.cells", "");
  expect_bad([&] { gw::parse_study(good_study() + "[deckflow]\ncell = 3000\n", "t.toml"); }, "deckflow.cell", "");
}

// Ensembles: `seeds` runs every condition once per seed, named <condition>_s<seed>, each its
// own realisation; with seed_mode "sea_state" a seed's realisation is shared across the
// headings and speeds of one sea state, as `seed` does. `seed` and `seeds` exclude each other.
TEST(Study, EnsembleSeeds) {
  const auto tab = gw::load_seastates(data / "seastates.toml");
  const auto one = gw::expand_study(gw::parse_study(good_study("seed = 7", "seed = 3"), "t.toml"), tab);
  const auto ens = gw::expand_study(gw::parse_study(good_study("seed = 7", "seeds = [3, 11]"), "t.toml"), tab);
  ASSERT_EQ(ens.size(), 2 * one.size());
  for (size_t i = 0; i < one.size(); ++i) {
    const auto &a = ens[2 * i], &b = ens[2 * i + 1];
    EXPECT_EQ(a.name, one[i].name + "_s3");
    EXPECT_EQ(b.name, one[i].name + "_s11");
    EXPECT_EQ(a.condition, one[i].name);
    EXPECT_EQ(one[i].condition, one[i].name);
    EXPECT_EQ(a.seed, one[i].seed);  // seeds = [3, ...] gives seed = 3's realisation first
    EXPECT_NE(a.seed, b.seed);
    EXPECT_EQ(a.heading_deg, b.heading_deg);
  }
  EXPECT_EQ(ens[0].seed, ens[2].seed);  // same sea state, another speed: the same sea
  const auto shipped = gw::load_study(data / "ensemble" / "study.toml");
  EXPECT_EQ(shipped.seeds.size(), 10u);
  EXPECT_EQ(shipped.duration_s, 10800);
  expect_bad([&] { gw::parse_study(good_study("seed = 7", "seed = 7\nseeds = [1]"), "t.toml"); }, "seeds",
             "not both");
  expect_bad([&] { gw::parse_study(good_study("seed = 7", "seeds = [1, 1]"), "t.toml"); }, "seeds", "listed twice");
  expect_bad([&] { gw::parse_study(good_study("seed = 7", "seeds = [1.5]"), "t.toml"); }, "seeds", "whole number");
}
