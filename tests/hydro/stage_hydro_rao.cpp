// motion hydro -> hydro.h5 -> motion rao in-process: file contents, the long-wave heave RAO
// limit, NaN outside the computed band, and bad input leaving no output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "gw/errors.h"
#include "gw/h5.h"
#include "gw/motion/bodies.h"
#include "gw/motion/hydro_run.h"
#include "gw/motion/rao.h"

using namespace gw::motion;
namespace fs = std::filesystem;

namespace {
fs::path tmpdir() {
  fs::path d = fs::path(GW_BINARY_DIR) / "test_tmp" / "hydro";
  fs::create_directories(d);
  return d;
}
HydroRun hemisphere_run(const fs::path& out) {
  HydroRun run;
  run.mesh = bodies::hemisphere(1.0, 8, 12, true);
  run.bem.rho = 1000.0;
  run.bem.omega = {0.2, 0.8, 1.6, 2.4, 3.2};
  run.bem.heading = {std::numbers::pi, std::numbers::pi / 2};
  run.mass.mass_kg = 0.0;  // free floating: rho V
  run.mass.cog = Eigen::Vector3d(0, 0, -0.2);
  run.mass.gyration = Eigen::Vector3d(0.5, 0.5, 0.5);
  run.out = out;
  return run;
}
}  // namespace

TEST(HydroStage, WritesFileAndRao) {
  fs::path d = tmpdir(), h = d / "hydro.h5", r = d / "rao.h5";
  fs::remove(h);
  HydroRun run = hemisphere_run(h);
  run.wamit_prefix = (d / "hemi").string();
  auto prov = gw::Provenance::make("motion", "motion hydro (test)");
  run_hydro(run, prov);
  ASSERT_TRUE(fs::exists(h));
  EXPECT_TRUE(fs::exists(d / "hemi.1"));
  EXPECT_TRUE(fs::exists(d / "hemi.3"));
  {
    gw::h5::Reader in(h, "greenwater.hydro");
    in.expect_dims("/added_mass", {5, 6, 6});
    in.expect_dims("/radiation_damping", {5, 6, 6});
    in.expect_dims("/added_mass_inf", {6, 6});
    in.expect_dims("/excitation_re", {2, 5, 6});
    in.expect_dims("/excitation_im", {2, 5, 6});
    EXPECT_EQ(in.attr_string("/", "time_convention"), "exp(+i omega t)");
  }
  RaoOptions o;
  o.hydro = h;
  o.out = r;
  o.speed_ms = 0.0;
  o.heading = {std::numbers::pi};
  RaoResult res = run_rao(o, prov);
  // Long waves: the body follows the surface, |heave RAO| -> 1 (K a = 0.004 here).
  EXPECT_NEAR(std::abs(res.rao[0][0](2)), 1.0, 0.02);
  EXPECT_EQ(res.n_outside, 0);
  // Forward speed in head seas raises omega_e above the band for the upper frequencies: NaN.
  o.speed_ms = 5.0;
  RaoResult fast = run_rao(o, prov);
  EXPECT_GT(fast.n_outside, 0);
  EXPECT_TRUE(std::isnan(fast.rao[0].back()(2).real()));
  EXPECT_TRUE(std::isfinite(fast.rao[0][0](2).real()));
  // A heading not computed in hydro.h5 is an input error.
  o.heading = {0.3};
  EXPECT_THROW(run_rao(o, prov), gw::BadInput);
}

TEST(HydroStage, BadInputLeavesNoOutput) {
  fs::path d = tmpdir(), h = d / "bad.h5";
  fs::remove(h);
  auto prov = gw::Provenance::make("motion", "motion hydro (test)");
  HydroRun run = hemisphere_run(h);
  run.bem.omega = {0.5, -1.0};
  EXPECT_THROW(run_hydro(run, prov), gw::BadInput);
  EXPECT_FALSE(fs::exists(h));
  EXPECT_FALSE(fs::exists(d / "bad.h5.tmp"));

  run = hemisphere_run(h);
  for (auto& v : run.mesh.vertices) v.z() += 2.0;  // all above the waterline
  EXPECT_THROW(run_hydro(run, prov), gw::BadFile);
  EXPECT_FALSE(fs::exists(h));

  run = hemisphere_run(h);
  run.bem.heading.clear();
  EXPECT_THROW(run_hydro(run, prov), gw::BadInput);
  EXPECT_FALSE(fs::exists(h));

  // a corrupt hydro.h5 is refused by rao
  std::ofstream(d / "junk.h5") << "not hdf5";
  RaoOptions o;
  o.hydro = d / "junk.h5";
  o.out = d / "rao_bad.h5";
  o.heading = {std::numbers::pi};
  EXPECT_THROW(run_rao(o, prov), gw::BadFile);
  EXPECT_FALSE(fs::exists(d / "rao_bad.h5"));
}
