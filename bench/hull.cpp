// Cost of the hull pipeline pieces: parametric mesh generation, upright hydrostatics, a GZ
// point (Newton on sinkage), and GDF/STL reading, for the CG47 at default and fine resolution.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "gw/hull.h"
#include "gw/hydrostatics.h"
#include "gw/mesh_io.h"
#include "gw/ship.h"

namespace {
template <class F>
double per_call_ms(F&& f, int reps) {
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
}
}  // namespace

int main() {
  gw::Ship s = gw::load_ship(std::filesystem::path(GW_SOURCE_DIR) / "data/ships/cg47.toml");
  for (int n : {64, 160}) {
    gw::HullMeshOptions o;
    o.stations = n;
    o.girth_below = n / 4;
    o.camber_m = s.deck.camber_m;
    gw::Mesh m = gw::hull_mesh(s.hull, o);
    volatile double sink = 0;
    double t_mesh = per_call_ms([&] { sink = sink + gw::hull_mesh(s.hull, o).faces.size(); }, 5);
    double t_hs = per_call_ms([&] { sink = sink + gw::hydrostatics(m).volume; }, 20);
    double t_gz = per_call_ms([&] { sink = sink + gw::righting_arm(m, s.mass.cog, 0.35).gz; }, 5);
    auto gdf = std::filesystem::temp_directory_path() / "bench_hull.gdf";
    auto stl = std::filesystem::temp_directory_path() / "bench_hull.stl";
    gw::write_gdf(m, gdf);
    gw::write_stl(m, stl, true);
    double t_gdf = per_call_ms([&] { sink = sink + gw::read_gdf(gdf).faces.size(); }, 5);
    double t_stl = per_call_ms([&] { sink = sink + gw::read_stl(stl).faces.size(); }, 5);
    std::printf("cg47 %zu panels: mesh %.2f ms, hydrostatics %.3f ms (%.1f ns/panel), GZ at 20 deg %.2f ms "
                "(%.1f hydrostatics evaluations), read GDF %.2f ms, read binary STL %.2f ms\n",
                m.faces.size(), t_mesh, t_hs, 1e6 * t_hs / m.faces.size(), t_gz, t_gz / t_hs, t_gdf, t_stl);
    std::filesystem::remove(gdf);
    std::filesystem::remove(stl);
  }
  return 0;
}
