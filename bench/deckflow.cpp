// deckflow benchmarks (issue 4, "Speed"): second-order scheme throughput on a large dam break
// at 1 and 2 threads, and a 30-minute deck run driven by a motion file. Prints figures only.
#include <omp.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gw/deckflow/deck.h"
#include "gw/deckflow/scenario.h"
#include "gw/deckflow/solver.h"
#include "gw/h5.h"
#include "gw/units.h"

using namespace gw::deckflow;
namespace fs = std::filesystem;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Square tank of n x n cells (1 m), a 10 m column over a quarter of it, 1 m elsewhere.
struct DamBreak {
  Domain d;
  std::vector<double> h, z;
  explicit DamBreak(int n) {
    d.nx = d.ny = n;
    d.dx = d.dy = 1.0;
    d.fluid.assign(size_t(n) * n, 1);
    d.zb.assign(d.fluid.size(), 0.0);
    d.faces = d.boundary_candidates();  // closed tank: reflecting walls
    h.assign(d.fluid.size(), 1.0);
    z.assign(d.fluid.size(), 0.0);
    for (int j = 0; j < n / 2; ++j)
      for (int i = 0; i < n / 2; ++i) h[size_t(j) * n + i] = 10.0;
  }
};

double cpu_now(clockid_t c) {
  timespec t;
  clock_gettime(c, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct DamRate {
  double wall_rate = 0, cpu_rate = 0;  // M cell updates per wall second / per CPU second (all threads)
};

// The machine is shared: the rate per CPU second is the per-core figure, the wall rate is
// what this run got.
DamRate dam_break(int n, int threads, double t_sim) {
  DamBreak b(n);
  ScenarioGravity g;
  Params p;
  p.threads = threads;
  Solver s(b.d, p, g);
  s.set_state(b.h, b.z, b.z);
  s.advance_to(0.02);  // warm-up
  const long st0 = s.total_substeps();
  const Timing T0 = s.timing();
  const double t0 = now(), c0 = cpu_now(CLOCK_PROCESS_CPUTIME_ID);
  s.advance_to(0.02 + t_sim);
  const double el = now() - t0, cpu = cpu_now(CLOCK_PROCESS_CPUTIME_ID) - c0;
  const long steps = s.total_substeps() - st0;
  const double cells = double(n) * n;
  const Timing& T = s.timing();
  DamRate r{cells * steps / el / 1e6, cells * steps / cpu / 1e6};
  std::printf("dam break %5d^2 cells, %d thread(s): %5ld steps in %7.3f s wall, %7.3f s CPU: %6.1f M cell updates/s "
              "wall, %6.1f M per CPU second (one update = one cell through both RK2 stages)\n",
              n, threads, steps, el, cpu, r.wall_rate, r.cpu_rate);
  std::printf("    main-thread CPU s: sweeps %.3f, boundary faces %.3f, loads %.3f, step control %.3f\n",
              T.sweep - T0.sweep, T.boundary - T0.boundary, T.loads - T0.loads, T.other - T0.other);
  return r;
}

// A CG47-like forward deck (about the bow 55 m of a 161 m cruiser) and 30 min of harmonic
// heave and pitch in a regular head sea, written as motion.h5.
fs::path deck_motion(const gw::DeckModel& deck, double duration, double dt) {
  const double a = 3.0, lambda = 160.0, U = 10.0, k = 2 * gw::units::pi / lambda, w = std::sqrt(9.81 * k),
               we = w + k * U;
  const double za = 1.2, tha = 0.045;
  std::vector<double> t;
  for (long i = 0; i * dt <= duration + 1e-9; ++i) t.push_back(double(i) * dt);
  const size_t nt = t.size();
  std::vector<Eigen::Vector3d> pts;
  std::vector<int32_t> side;
  std::vector<double> nrm;
  for (int s : {+1, -1})
    for (double x = deck.x.front(); x < deck.x.back() - 0.1; x += 2.0) {
      pts.emplace_back(x, s * deck_half_breadth(deck, x), deck_z_side(deck, x));
      side.push_back(s);
      nrm.insert(nrm.end(), {0.0, double(s)});
    }
  pts.emplace_back(deck.x.back(), 0.0, deck_z_side(deck, deck.x.back()));
  side.push_back(0);
  nrm.insert(nrm.end(), {1.0, 0.0});
  const size_t np = pts.size();
  std::vector<double> pos(nt * 3, 0), vel(nt * 3, 0), acc(nt * 3, 0), eu(nt * 3, 0), er(nt * 3, 0), ea(nt * 3, 0),
      rel(nt * np), wv(nt * np * 3, 0), pf;
  for (auto& p : pts) pf.insert(pf.end(), {p.x(), p.y(), p.z()});
  for (size_t i = 0; i < nt; ++i) {
    // Irregular-looking: two components, the second at 1.3 we.
    const double ph = we * t[i], ph2 = 1.3 * we * t[i] + 1.0;
    const double z = -za * (std::cos(ph + k * 40) + 0.4 * std::cos(ph2));
    const double th = tha * (std::cos(ph + k * 60) + 0.4 * std::cos(ph2 + 0.5));
    pos[3 * i + 2] = z;
    vel[3 * i + 2] = za * we * (std::sin(ph + k * 40) + 0.52 * std::sin(ph2));
    acc[3 * i + 2] = za * we * we * (std::cos(ph + k * 40) + 0.676 * std::cos(ph2));
    eu[3 * i + 1] = th;
    er[3 * i + 1] = -tha * we * (std::sin(ph + k * 60) + 0.52 * std::sin(ph2 + 0.5));
    ea[3 * i + 1] = -tha * we * we * (std::cos(ph + k * 60) + 0.676 * std::cos(ph2 + 0.5));
    for (size_t p = 0; p < np; ++p) {
      const Eigen::Vector3d& r = pts[p];
      const double xs = r.x() * std::cos(th) + r.z() * std::sin(th);
      const double zs = z - r.x() * std::sin(th) + r.z() * std::cos(th);
      const double phase = k * xs + we * t[i];
      rel[i * np + p] = a * (std::cos(phase) + 0.4 * std::cos(1.3 * phase + 1.0)) - zs;
      wv[(i * np + p) * 3] = -a * w * std::cos(phase);
      wv[(i * np + p) * 3 + 2] = -a * w * std::sin(phase);
    }
  }
  fs::path path = fs::temp_directory_path() / "gw_bench_deckflow_motion.h5";
  gw::h5::Writer wr(path, "greenwater.motion", gw::Provenance::make("bench_deckflow", ""));
  wr.write("/time", t);
  wr.write("/body/position", pos.data(), {nt, 3});
  wr.write("/body/velocity", vel.data(), {nt, 3});
  wr.write("/body/acceleration", acc.data(), {nt, 3});
  wr.write("/body/euler", eu.data(), {nt, 3});
  wr.write("/body/euler_rate", er.data(), {nt, 3});
  wr.write("/body/euler_accel", ea.data(), {nt, 3});
  wr.write("/body/omega", er.data(), {nt, 3});
  wr.write("/body/alpha", ea.data(), {nt, 3});
  wr.write("/deck_edge/points", pf.data(), {np, 3});
  wr.write("/deck_edge/side", side);
  wr.write("/deck_edge/normal", nrm.data(), {np, 2});
  wr.write("/deck_edge/relative_elevation", rel.data(), {nt, np});
  wr.write("/deck_edge/water_velocity", wv.data(), {nt, np, 3});
  wr.attr("/", "ship", std::string("cg47-like"));
  wr.attr("/", "speed_ms", U);
  wr.attr("/", "heading_rad", gw::units::pi);
  wr.attr("/", "g", 9.81);
  wr.attr("/", "rho", 1025.0);
  wr.commit();
  return path;
}

gw::DeckModel cg47_like_deck() {
  gw::DeckModel d;
  d.x = {25.0, 40.0, 55.0, 68.0, 80.5};
  d.half_breadth = {8.6, 8.0, 6.4, 3.6, 0.4};
  d.z_side = {6.4, 6.9, 7.6, 8.4, 9.3};
  d.camber_m = 0.25;
  d.x_aft_m = 25.0;
  d.walls.push_back({"bulkhead", {25.0, -6.0}, {25.0, 6.0}, 4.0, {1.0, 0.0}});
  return d;
}

// The deck-flow computation of run_deck() alone (no recording of fields and panel series):
// the same grid, parameters and motion, advance_to() through every motion time. Returns the
// wall time of the time loop.
struct SolverRun {
  double wall = 0, cpu = 0;
  long substeps = 0;
  Timing timing;
};
SolverRun deck_solver_only(const gw::DeckModel& deck, const fs::path& motion, int threads) {
  MotionInput mi = read_motion(motion);
  DeckGridOptions go;
  go.target_cells = 2500;
  Domain dom = build_deck_domain(deck, mi, go);
  Params p;
  p.threads = threads;
  p.h_valid_max = 0.55 * 16.0 * std::max(dom.dx, dom.dy) / (2 * gw::units::pi);  // as run_deck()
  MotionEnvironment env(mi);
  Solver s(dom, p, env);
  s.set_time(mi.t.front());
  std::vector<double> z(size_t(dom.nx) * dom.ny, 0.0);
  s.set_state(z, z, z);
  s.reset_interval(true);
  const double t0 = now();
  timespec c0, c1;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
  for (size_t k = 1; k < mi.n_time(); ++k) {
    s.reset_interval(false);
    s.advance_to(mi.t[k]);
  }
  const double el = now() - t0;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
  SolverRun r;
  r.wall = el;
  r.cpu = double(c1.tv_sec - c0.tv_sec) + 1e-9 * double(c1.tv_nsec - c0.tv_nsec);
  r.substeps = s.total_substeps();
  r.timing = s.timing();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  // bench_deckflow [deck run duration s, default 1800] [all | dam | dam1 (1 thread only) | deck | solver (deck run without recording only)]
  const double duration = argc > 1 ? std::atof(argv[1]) : 1800.0;
  const std::string what = argc > 2 ? argv[2] : "all";
  std::printf("deckflow benchmarks (2nd order MUSCL-MC, two-rarefaction Godunov / HLLC flux, hydrostatic reconstruction, "
              "SSP-RK2, double)\n");
  double load[3] = {0, 0, 0};
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
    std::fclose(f);
  }
  std::printf("OpenMP max threads: %d; load average before the runs %.2f (other processes share the cores: wall "
              "figures are what this run got)\n",
              omp_get_max_threads(), load[0]);
  DamRate big1, big2;
  if (what == "all" || what == "dam" || what == "dam1") {
    for (int n : {256, 1024}) {
      const double t_sim = n >= 1024 ? 0.3 : 1.0;
      const DamRate r1 = dam_break(n, 1, t_sim);
      if (what != "dam1") {
        const DamRate r2 = dam_break(n, 2, t_sim);
        std::printf("    2-thread speed-up (wall, against the 1-thread run above): %.2f\n", r2.wall_rate / r1.wall_rate);
        if (n == 1024) big2 = r2;
      }
      if (n == 1024) big1 = r1;
    }
    std::printf("FIGURE dam break 1024^2, 1 thread: %.1f M cell updates/s wall, %.1f M per CPU second (goal >= 60)\n",
                big1.wall_rate, big1.cpu_rate);
    if (what != "dam1")
      std::printf("FIGURE dam break 1024^2, 2-thread scaling (wall rate ratio): %.2f (goal near 2)\n",
                  big2.wall_rate / big1.wall_rate);
  }
  if (what == "dam" || what == "dam1") return 0;
  const gw::DeckModel deck = cg47_like_deck();
  const double dt = 0.1;
  fs::path motion = deck_motion(deck, duration, dt);
  DeckRunOptions o;
  o.grid.target_cells = 2500;
  o.params.threads = 1;
  const double t0 = now();
  DeckRunResult r;
  if (what != "solver") r = run_deck(deck, motion, o, gw::Provenance::make("bench", ""));
  const double el = now() - t0;
  if (what != "solver") {
    std::printf("%.0f-s deck run (CG47-like bow deck, %d deck cells, motion step %.2f s, 1 thread): %.2f s wall "
                "(goal <= 5 s for 1800 s), %ld sub-steps, max volume %.1f m^3, inflow %.1f m^3, mass error %.1e\n",
                duration, r.deck_cells, dt, el, r.substeps, r.max_volume, r.inflow, r.mass_error);
    std::printf("    time loop CPU %.2f s: sweeps %.3f, boundary faces %.3f, loads %.3f, step control %.3f\n", r.run_cpu_s,
                r.timing.sweep, r.timing.boundary, r.timing.loads, r.timing.other);
  }
  const SolverRun r1 = deck_solver_only(deck, motion, 1);
  const double es = r1.wall, cpu = r1.cpu;
  const long subs = r1.substeps;
  const Timing& ts = r1.timing;
  std::printf("%.0f-s deck run, solver only (the same run without recording, 1 thread): %.2f s wall, %.2f s CPU (goal "
              "<= 5 s for 1800 s), %ld sub-steps: %.1f us per sub-step, active box %.0f cells on average\n",
              duration, es, cpu, subs, 1e6 * es / double(std::max(subs, 1L)), ts.box_cells / double(std::max(subs, 1L)));
  std::printf("    main-thread CPU s: sweeps %.3f (%.1f M box-cell updates/s; %.0f cells swept on average, the active "
              "columns of the deck spans: %.1f M swept-cell updates/s), boundary faces %.3f, loads %.3f, step control %.3f\n",
              ts.sweep, ts.box_cells / ts.sweep / 1e6, ts.active_cells / double(std::max(subs, 1L)),
              ts.active_cells / ts.sweep / 1e6, ts.boundary, ts.loads, ts.other);
  std::printf("FIGURE %.0f-s CG47-like deck run (solver): %.2f s wall, %.2f s CPU (goal <= 5 s for 1800 s)\n", duration,
              es, cpu);
  const SolverRun r2 = deck_solver_only(deck, motion, 2);
  std::printf("FIGURE %.0f-s CG47-like deck run (solver, 2 threads requested; boxes under 2 x 16384 cells run on one): "
              "%.2f s wall (%.2f x the 1-thread wall time), %ld sub-steps\n",
              duration, r2.wall, r2.wall / es, r2.substeps);
  // The study's way to use both cores: one case per core (make -j2). Two solver-only runs at
  // once, one thread each: cases per wall second against the single run above.
  {
    SolverRun pa, pb;
    const double tp = now();
    std::thread ta([&] { pa = deck_solver_only(deck, motion, 1); });
    std::thread tb([&] { pb = deck_solver_only(deck, motion, 1); });
    ta.join(), tb.join();
    const double ep = now() - tp;
    std::printf("FIGURE %.0f-s CG47-like deck run (solver), two cases at once, one per core: %.2f s wall for both "
                "(%.2f s, %.2f s each): throughput %.2f x one case at a time\n",
                duration, ep, pa.wall, pb.wall, 2.0 * es / ep);
  }
  if (what != "solver") std::printf("FIGURE %.0f-s CG47-like deck run with recording (run_deck, no file): %.2f s wall\n", duration, el);
  if (what == "solver") {
    fs::remove(motion);
    return 0;
  }
  fs::path out = fs::temp_directory_path() / "gw_bench_deckflow.h5";
  o.out = out;
  o.field_every = 10;
  const double t1 = now();
  run_deck(deck, motion, o, gw::Provenance::make("bench", ""));
  std::printf("  the same run writing deckflow.h5 (fields every 10th motion step): %.2f s wall\n", now() - t1);
  fs::remove(motion);
  fs::remove(out);
  fs::path x = out;
  fs::remove(x.replace_extension(".xdmf"));
  return 0;
}
