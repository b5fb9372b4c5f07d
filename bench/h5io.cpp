// HDF5 handoff I/O (issue 12, "Corruption at rest"): write and read time of a deckflow.h5 of
// the study's largest size (30 min at 0.1 s, depth fields every 0.5 s, 2526 deck panels; README:
// "up to 0.3 GB") through gw::h5::Writer and gw::h5::Reader, so the cost of the per-chunk
// checksums can be compared with and without them. Prints figures only.
//
// The data are synthetic but shaped like a deck run: the water comes in bursts, so the dry
// chunks are zeros (cheap to compress) and the wet ones carry full-mantissa values (dear to
// compress); the mix gives the on-disk size of a wet SS8 case.
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "gw/h5.h"
#include "gw/stage.h"

namespace fs = std::filesystem;

namespace {

double wall() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double cpu() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Water depth-like value at time k of a record of n samples, at cell q (column q % m of m): zero outside
// bursts of green water (about 60 % of the time), a travelling hump inside them with a
// full-mantissa ripple. Tuned so the file compresses as a wet SS8 case does (README: about
// 0.3 GB on disk).
float burst(size_t k, size_t n, size_t q, size_t m, double scale) {
  const double t = double(k) / double(n);
  const double env = std::sin(2 * M_PI * 23 * t);
  if (env < -0.3) return 0.0f;
  const double x = double(q % m) / double(m), c = std::fmod(7 * t, 1.0);
  const double v = (env + 0.3) / 1.3 * std::exp(-3 * (x - c) * (x - c));
  uint64_t h = (uint64_t(k) << 32 | uint64_t(q)) * 0x9E3779B97F4A7C15ull;  // a fixed hash: solver-like noise
  h ^= h >> 29;
  return float(scale * v * (1 + 1e-3 * (double(h % 1000003) / 1000003.0 - 0.5)));
}

}  // namespace

int main() {
  const size_t nt = 18000, np = 2526, nf = 3600, ny = 40, nx = 160;
  const fs::path path = fs::temp_directory_path() / "bench_h5io_deckflow.h5";
  gw::Provenance prov;
  prov.tool = "bench_h5io";
  prov.version = "bench";

  std::vector<float> field(nf * ny * nx), series(nt * np);
  for (size_t k = 0; k < nf; ++k)
    for (size_t c = 0; c < ny * nx; ++c) field[k * ny * nx + c] = burst(k, nf, c, nx, 1.5);
  for (size_t k = 0; k < nt; ++k)
    for (size_t q = 0; q < np; ++q) series[k * np + q] = burst(k, nt, q, 160, 2e4);
  std::vector<double> time(nt), ftime(nf);
  for (size_t k = 0; k < nt; ++k) time[k] = 0.1 * double(k);
  for (size_t k = 0; k < nf; ++k) ftime[k] = 0.5 * double(k);
  const double raw_mb = double(3 * field.size() + series.size()) * 4 / 1e6;

  // A deck run's datasets at these sizes (deckflow/src/output.cpp): three depth fields, the deck
  // pressure series (schema version 3 stores no deck force or wetted area), and the small
  // required rest of greenwater.deckflow.
  std::vector<double> gx(nx), gy(ny), zb(ny * nx, 0.0), area(np, 0.25), ctr(np * 3, 0.0), nrm(np * 3, 0.0);
  std::vector<uint8_t> mask(ny * nx, 1), flag(nt, 0);
  std::vector<int32_t> subs(nt, 1);
  const int repeats = std::getenv("BENCH_H5IO_REPEATS") ? std::atoi(std::getenv("BENCH_H5IO_REPEATS")) : 2;
  double w_wall = 1e30, w_cpu = 1e30, r_wall = 1e30, r_cpu = 1e30;
  for (int rep = 0; rep < repeats; ++rep) {
    const double w0 = wall(), c0 = cpu();
    {
      gw::h5::Writer w(path, "greenwater.deckflow", prov);
      w.write("/time", time);
      w.write("/grid/x", gx);
      w.write("/grid/y", gy);
      w.write("/grid/mask", mask.data(), {ny, nx});
      w.write("/grid/z_bed", zb.data(), {ny, nx});
      w.write("/fields/time", ftime);
      w.write("/fields/h", field.data(), {nf, ny, nx}, true);
      w.write("/fields/hu", field.data(), {nf, ny, nx}, true);
      w.write("/fields/hv", field.data(), {nf, ny, nx}, true);
      w.write("/surfaces/deck/panel_area", area);
      w.write("/surfaces/deck/panel_center", ctr.data(), {np, 3});
      w.write("/surfaces/deck/panel_normal", nrm.data(), {np, 3});
      w.write("/surfaces/deck/pressure", series.data(), {nt, np}, true);
      for (const char* d : {"/budget/volume", "/budget/inflow", "/budget/outflow", "/budget/clipped",
                            "/budget/film_drained", "/validity/max_depth", "/validity/min_gn"})
        w.write(d, time);
      w.write("/validity/depth_exceeded", flag.data(), {nt});
      w.write("/validity/gn_nonpositive", flag.data(), {nt});
      w.write("/validity/substeps", subs);
      w.commit();
    }
    w_wall = std::min(w_wall, wall() - w0), w_cpu = std::min(w_cpu, cpu() - c0);
    // Read back as loads does: every large dataset whole.
    const double w1 = wall(), c1 = cpu();
    {
      gw::h5::Reader r(path, "greenwater.deckflow");
      double sum = 0;
      for (const char* d : {"/fields/h", "/fields/hu", "/fields/hv"}) sum += r.read_f32(d)[nf * ny * nx / 2];
      sum += r.read_f32_or_f64("/surfaces/deck/pressure")[nt * np / 2];
      if (sum == -1) std::printf("unexpected\n");
    }
    r_wall = std::min(r_wall, wall() - w1), r_cpu = std::min(r_cpu, cpu() - c1);
  }
  const double mb = double(fs::file_size(path)) / 1e6;
  std::printf("deckflow-sized file: %.0f MB raw, %.0f MB on disk\n", raw_mb, mb);
  std::printf("write (best of %d): %.2f s wall, %.2f s CPU\n", repeats, w_wall, w_cpu);
  std::printf("read  (best of %d): %.2f s wall, %.2f s CPU\n", repeats, r_wall, r_cpu);
  if (!std::getenv("BENCH_H5IO_KEEP")) fs::remove(path);
  return 0;
}
