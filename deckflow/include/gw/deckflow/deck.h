// The ship deck as a deck-flow domain, and the motion.h5 input that drives it.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gw/deckflow/scenario.h"
#include "gw/deckflow/solver.h"
#include "gw/ship.h"
#include "gw/stage.h"

namespace gw::deckflow {

// motion.h5 as deckflow reads it (schema greenwater.motion).
struct MotionInput {
  std::filesystem::path path;
  std::vector<double> t;
  std::vector<Eigen::Vector3d> pos, vel, acc, euler, omega, alpha;  // per time
  std::vector<Eigen::Vector3d> points;                             // deck-edge points, body
  std::vector<int32_t> side;
  std::vector<Eigen::Vector2d> normal;
  std::vector<double> rel_elev;        // [n_time * n_point]
  std::vector<double> water_velocity;  // [n_time * n_point * 3], seakeeping, earth-relative
  double speed = 0, g = 9.81, rho = 1025;
  std::string ship;
  size_t n_time() const { return t.size(); }
  size_t n_point() const { return points.size(); }
};

// Reads and checks motion.h5; BadFile (exit 4) when it is not a motion file, has no
// deck-edge data or inconsistent sizes.
MotionInput read_motion(const std::filesystem::path& path);


// Effective gravity and deck-edge forcing from a motion file, linear in time between samples.
class MotionEnvironment : public Environment {
 public:
  explicit MotionEnvironment(const MotionInput& m);
  Field field(double t) const override;
  int n_edge_points() const override { return int(m_.n_point()); }
  void edge(double t, double* elev, double* vx, double* vy) const override;

 private:
  const MotionInput& m_;
  std::vector<Eigen::Vector3d> gb_, ab_;  // R^T g and R^T a_O per sample (body)
  std::vector<double> vrel_;              // [n_time * n_point * 2] water velocity relative to the deck point
  void locate(double t, size_t& k, double& w) const;
};

// Deck geometry helpers from the station data (ship.h's documented formulas).
double deck_half_breadth(const DeckModel& d, double x);
double deck_z_side(const DeckModel& d, double x);
double deck_z(const DeckModel& d, double x, double y);

struct DeckGridOptions {
  double cell_size = 0;     // m; 0: chosen so that the deck has about target_cells cells
  int target_cells = 3000;
  std::string ship_file;    // for messages
};

// Grid, mask, bed, boundary faces (deck edges with the nearest deck-edge points, bulwarks,
// bulkheads, the open aft boundary) and wall panels. BadInput for a deck outline that does
// not close or a wall outside the deck.
Domain build_deck_domain(const DeckModel& deck, const MotionInput& motion, const DeckGridOptions& opt);

struct DeckRunOptions {
  DeckGridOptions grid;
  Params params;  // h_valid_max <= 0 or inf: 1.4 cell sizes; h_abort inf: from the motion (docs/deckflow.md)
  // Store h, hu, hv every field_every-th motion time; 0: every round(field_interval_s / mean
  // motion step) motion times (at least 1), about 0.5 s of simulated time.
  int field_every = 0;
  double field_interval_s = 0.5;
  std::filesystem::path out;
  std::string ship_name;
  double max_output_gb = 0, max_memory_gb = 0;  // <= 0: no limit (the CLI's defaults: 4 and 8 GB)
};

struct DeckRunResult {
  double mass_error = 0;
  long substeps = 0;
  double max_volume = 0, inflow = 0, outflow = 0;
  int deck_cells = 0;
  int field_every = 1;  // the interval used, in motion times
  Timing timing;
  double run_cpu_s = 0;  // CPU seconds of the calling thread for the time loop
};

DeckRunResult run_deck(const DeckModel& deck, const std::filesystem::path& motion_file, const DeckRunOptions& opt,
                       Provenance prov);

}  // namespace gw::deckflow
