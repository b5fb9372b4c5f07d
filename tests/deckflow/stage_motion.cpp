// deckflow driven by a motion file: a ship deck heaving and pitching harmonically at the
// encounter frequency of a regular head wave, the relative elevation at the deck-edge points
// computed from that wave and motion (issue 4). Also the bad-input cases of `deckflow --motion`.
#include <gtest/gtest.h>

#include "gw/motion_file.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "gw/deckflow/deck.h"
#include "gw/errors.h"
#include "gw/h5.h"
#include "gw/units.h"
#include "helpers.h"
#include "motion_fixture.h"

using namespace gw::deckflow;
using dftest::test_deck;
using dftest::write_motion;
namespace fs = std::filesystem;

namespace {

DeckRunOptions options(const fs::path& out) {
  DeckRunOptions o;
  o.grid.target_cells = 2000;
  o.grid.ship_file = "test_deck";
  o.out = out;
  o.params.h_min = 1e-4;
  return o;
}

}  // namespace

TEST(StageMotion, HeaveAndPitchInHeadWave) {
  const gw::DeckModel deck = test_deck();
  fs::path motion = write_motion("motion_head.h5", deck, 16.0);
  fs::path out = dftest::tmp_dir() / "deckflow_head.h5";
  fs::remove(out);
  DeckRunResult r = run_deck(deck, motion, options(out), gw::Provenance::make("deckflow", "test"));
  EXPECT_GE(r.deck_cells, 1500);
  EXPECT_GT(r.inflow, 10.0);   // green water came on deck
  EXPECT_GT(r.outflow, 1.0);   // and left over the edges
  EXPECT_LT(r.mass_error, 1e-12);
  ASSERT_TRUE(fs::exists(out));
  ASSERT_TRUE(fs::exists(dftest::tmp_dir() / "deckflow_head.xdmf"));
  gw::h5::Reader f(out, "greenwater.deckflow");
  gw::h5::Dims d;
  auto t = f.read_f64("/time");
  EXPECT_EQ(t.size(), 161u);
  // Panel forces = pressure x panel area (schema version 3 stores no force).
  auto force = [&](const std::string& g) {
    auto p = f.read_f32_or_f64("/surfaces/" + g + "/pressure", &d, 2);
    const auto A = f.read_f64("/surfaces/" + g + "/panel_area");
    EXPECT_EQ(d[1], A.size()) << g;
    for (size_t k = 0; k < p.size(); ++k) p[k] *= A[k % A.size()];
    return p;
  };
  auto bhF = force("bulkhead"), bwF = force("bulwark_port"), bwS = force("bulwark_stbd");
  auto deckF = force("deck");
  double mdeck = 0, mbh = 0, mport = 0, mstbd = 0;
  for (double v : deckF) mdeck = std::max(mdeck, v);
  for (double v : bhF) mbh = std::max(mbh, v);
  for (double v : bwF) mport = std::max(mport, v);
  for (double v : bwS) mstbd = std::max(mstbd, v);
  EXPECT_GT(mdeck, 1e3);
  EXPECT_GT(mbh, 1e3);  // water reached the bulkhead
  EXPECT_GT(mport, 0.0);
  // Head seas and a symmetric deck: port and starboard bulwark loads agree, step by step, through
  // the first shipping event (water reaches the bulwarks at 3.6 s). Later the two sides drift
  // apart: the solver is not mirror-symmetric to the last bit (a wet/dry decision at h_min can
  // go either way on mirrored cells), and the sloshing amplifies it (to 1e-3 of the peak here).
  {
    const size_t np = bwF.size() / t.size();
    ASSERT_EQ(bwS.size(), bwF.size());
    double first = 0, worst = 0;
    for (size_t n = 0; n < t.size() && t[n] <= 8.0; ++n) {
      double p = 0, q = 0;
      for (size_t k = 0; k < np; ++k) p += bwF[n * np + k], q += bwS[n * np + k];
      first = std::max(first, p), worst = std::max(worst, std::abs(p - q));
    }
    EXPECT_GT(first, 1e3);
    EXPECT_LT(worst, 1e-6 * first);
    EXPECT_NEAR(mport, mstbd, 1e-2 * mport);
  }
  auto vol = f.read_f64("/budget/volume"), in = f.read_f64("/budget/inflow"), outv = f.read_f64("/budget/outflow");
  EXPECT_LT(std::abs(vol.back() - in.back() + outv.back()), 1e-12 * in.back());
  EXPECT_TRUE(f.has("/validity/depth_exceeded"));
  EXPECT_TRUE(f.has("/deck_edge/relative_elevation"));
  EXPECT_TRUE(f.has("/fields/h"));
  // Default field interval for ship runs: round(0.5 s / 0.1 s) = every 5th motion time, and the
  // XDMF sidecar lists exactly the stored times.
  EXPECT_EQ(r.field_every, 5);
  auto ft = f.read_f64("/fields/time");
  ASSERT_EQ(ft.size(), 33u);  // motion times 0, 5, ..., 160
  for (size_t i = 0; i < ft.size(); ++i) EXPECT_EQ(ft[i], t[5 * i]) << i;
  const gw::h5::Dims md = f.dims("/grid/mask");
  EXPECT_EQ(f.dims("/fields/h"), (gw::h5::Dims{33, md[0], md[1]}));
  const std::string xdmf = dftest::read_text(dftest::tmp_dir() / "deckflow_head.xdmf");
  size_t n_times = 0;
  for (size_t pos = 0; (pos = xdmf.find("<Time Value=", pos)) != std::string::npos; ++pos) ++n_times;
  EXPECT_EQ(n_times, ft.size());
  EXPECT_NE(xdmf.find(fmt::format("<Time Value=\"{:.17g}\"/>", ft.back())), std::string::npos);
  // Schema v3: the panel series in single precision, and nothing that is a product of stored
  // data (docs/study.md, "Disk footprint"): no force (= pressure x area), no deck wetted area or
  // pressure_wetted, no deck-edge accelerations or effective gravity (from /body).
  for (const char* ds : {"/surfaces/deck/pressure", "/surfaces/bulkhead/pressure", "/surfaces/bulkhead/wetted_area"}) {
    gw::h5::Handle h(H5Dopen2(f.file(), ds, H5P_DEFAULT), H5Dclose);
    gw::h5::Handle ty(H5Dget_type(h.get()), H5Tclose);
    EXPECT_EQ(H5Tget_size(ty.get()), 4u) << ds;
  }
  EXPECT_EQ(f.version(), 3);
  for (const std::string g : {"deck", "bulkhead", "bulwark_port", "bulwark_stbd"}) {
    EXPECT_TRUE(f.has("/surfaces/" + g + "/pressure")) << g;
    EXPECT_FALSE(f.has("/surfaces/" + g + "/force")) << g;
    EXPECT_FALSE(f.has("/surfaces/" + g + "/pressure_wetted")) << g;
    EXPECT_EQ(f.has("/surfaces/" + g + "/wetted_area"), g != "deck") << g;
  }
  EXPECT_FALSE(f.has("/deck_edge/acceleration"));
  EXPECT_FALSE(f.has("/deck_edge/effective_gravity"));
  size_t wet = 0;
  for (double v : deckF) wet += v > 0;
  EXPECT_GT(wet, 1000u);
  // A loaded wall panel is wetted, over at most its area: the mean wetted pressure,
  // pressure x area / wetted area, is defined and not below the pressure.
  {
    const auto p = f.read_f32_or_f64("/surfaces/bulkhead/pressure"), w = f.read_f32_or_f64("/surfaces/bulkhead/wetted_area");
    const auto A = f.read_f64("/surfaces/bulkhead/panel_area");
    size_t loaded = 0;
    for (size_t k = 0; k < p.size(); ++k) {
      if (p[k] <= 0) continue;
      ++loaded;
      EXPECT_GT(w[k], 0.0) << k;
      EXPECT_LE(w[k], A[k % A.size()] * (1 + 0x1p-23)) << k;
    }
    EXPECT_GT(loaded, 0u);
  }
  // The body kinematics loads computes the panel accelerations from are motion.h5's, bit for bit.
  gw::h5::Reader m(motion, "greenwater.motion");
  for (const char* ds : {"/body/euler", "/body/acceleration", "/body/omega", "/body/alpha"})
    EXPECT_EQ(f.read_f64(ds), m.read_f64(ds)) << ds;
  EXPECT_EQ(f.read_f64("/deck_edge/relative_elevation"), m.read_f64("/deck_edge/relative_elevation"));
}

TEST(StageMotion, BadInputs) {
  const gw::DeckModel deck = test_deck();
  fs::path motion = write_motion("motion_ok.h5", deck, 2.0);
  fs::path out = dftest::tmp_dir() / "deckflow_bad.h5";
  fs::remove(out);
  auto prov = gw::Provenance::make("deckflow", "test");
  // Motion file without deck-edge data: BadFile (exit 4), no output.
  fs::path noedge = write_motion("motion_noedge.h5", deck, 2.0, false);
  EXPECT_THROW(run_deck(deck, noedge, options(out), prov), gw::BadFile);
  EXPECT_FALSE(fs::exists(out));
  // Deck outline that does not close (station arrays of different lengths).
  gw::DeckModel open = deck;
  open.half_breadth.pop_back();
  EXPECT_THROW(run_deck(open, motion, options(out), prov), gw::BadInput);
  EXPECT_FALSE(fs::exists(out));
  // Bulkhead outside the deck.
  gw::DeckModel outside = deck;
  outside.walls[0].a = {90.0, -5.0}, outside.walls[0].b = {90.0, 5.0};
  try {
    run_deck(outside, motion, options(out), prov);
    ADD_FAILURE() << "no error";
  } catch (const gw::BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("deck.walls[0]"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  // CFL limit that cannot be met within the allowed sub-steps: NumericalFailure (exit 5), no output.
  fs::path wet = write_motion("motion_cfl.h5", deck, 16.0);
  DeckRunOptions o = options(out);
  o.params.max_substeps = 2;
  EXPECT_THROW(run_deck(deck, wet, o, prov), gw::NumericalFailure);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}
