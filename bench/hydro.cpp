// Panel-solver benchmark (issue 3): floating hemisphere, 18 x 36 = 648 panels on the half
// body (1296 whole), 30 frequencies x 1 heading, all 6 DOFs, irregular-frequency lid on.
// Prints panels, frequencies, wall time, time per frequency, at 1 and at all threads, and
// the heave accuracy against Hulme (1982) at the Hulme frequencies in the band.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>

#include "gw/motion/bem.h"
#include "gw/motion/bodies.h"
#include "gw/motion/green.h"

using namespace gw::motion;

int main() {
  const double a = 1.0, g = 9.81, rho = 1000.0;
  auto t0 = std::chrono::steady_clock::now();
  green::init();
  double t_table = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  gw::Mesh mesh = bodies::hemisphere(a, 18, 36, true);
  BemOptions o;
  o.rho = rho;
  o.g = g;
  o.heading = {std::numbers::pi};
  for (int i = 0; i < 30; ++i) {
    double ka = 0.1 + (3.0 - 0.1) * i / 29.0;
    o.omega.push_back(std::sqrt(ka * g / a));
  }
  std::printf("bench_hydro: Green-function table built in %.3f s (once per process)\n", t_table);
  int nmax = omp_get_max_threads();
  for (int threads : {1, nmax}) {
    if (threads == 1 && nmax == 1) continue;
    o.threads = threads;
    auto t1 = std::chrono::steady_clock::now();
    std::clock_t c1 = std::clock();
    BemResult r = solve_bem(mesh, o);
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    double cpu = double(std::clock() - c1) / CLOCKS_PER_SEC;  // all threads: robust on a shared machine
    std::printf("threads %d: panels %d (half %d) + lid %d, unknowns %d per symmetry class, %zu frequencies x %zu "
                "heading, 6 DOF\n",
                threads, r.n_panels, r.n_panels / 2, r.n_lid, r.n_unknowns, o.omega.size(), o.heading.size());
    std::printf("  wall %.2f s (setup %.2f s, frequencies %.2f s), %.3f s per frequency; CPU %.2f s (%.3f s per "
                "frequency)\n",
                wall, r.setup_seconds, r.solve_seconds, r.solve_seconds / o.omega.size(), cpu, cpu / o.omega.size());
  }
  // Accuracy on the same mesh at Hulme's frequencies (benchmarks.md).
  const double ka[] = {0.1, 0.5, 1.0, 2.0, 3.0}, mu[] = {0.8627, 0.5861, 0.4284, 0.3884, 0.4111},
               la[] = {0.1816, 0.3391, 0.2484, 0.1031, 0.0452};
  o.omega.clear();
  for (double k : ka) o.omega.push_back(std::sqrt(k * g / a));
  o.threads = 0;
  BemResult r = solve_bem(mesh, o);
  double m0 = rho * 2.0 / 3.0 * std::numbers::pi;
  for (int i = 0; i < 5; ++i)
    std::printf("  ka %.1f: mu %+.2f %%, lambda %+.2f %% vs Hulme\n", ka[i], 100 * (r.A[i](2, 2) / m0 / mu[i] - 1),
                100 * (r.B[i](2, 2) / (m0 * o.omega[i]) / la[i] - 1));
  return 0;
}
