// Validation scenarios: a rectangular tank with blocks, an initial water column, a
// prescribed effective gravity and probes, from data/validation/NAME.toml (docs/deckflow.md).
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gw/deckflow/solver.h"
#include "gw/stage.h"

namespace gw::deckflow {

// Effective gravity of a scenario: g(t) = g0 + amplitude * sin(2 pi t / period + phase), or a
// table interpolated linearly in time (held constant outside it). Uniform over the tank.
class ScenarioGravity : public Environment {
 public:
  Eigen::Vector3d g0 = Eigen::Vector3d(0, 0, -9.81);
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
  double period = 1, phase = 0;
  std::vector<double> table_t;
  std::vector<Eigen::Vector3d> table_g;
  Field field(double t) const override;
};

struct DepthProbe {
  std::string name;
  double x = 0, y = 0;
  int i = 0, j = 0;
};

struct ForceProbe {
  std::string name;
  int panel = 0;  // wall panel of the domain
};

struct Scenario {
  std::string name;
  std::filesystem::path source;
  Domain domain;
  Params params;
  std::shared_ptr<ScenarioGravity> gravity;
  std::vector<double> times;  // output times, first = start
  std::vector<double> h0, hu0, hv0;
  bool at_rest = false;
  double level = 0;
  std::vector<DepthProbe> probes;
  std::vector<ForceProbe> force_probes;
  std::vector<std::string> panel_names;  // per wall panel
  std::string resolved;
};

// Reads and checks a scenario file (BadInput naming file:line and field on any error,
// unknown keys included).
Scenario load_scenario(const std::filesystem::path& path);

struct ScenarioResult {
  std::vector<double> t;
  std::vector<std::vector<double>> depth;  // [time][probe]
  std::vector<std::vector<double>> force;  // [time][force probe]
  std::vector<double> volume, inflow, outflow;
  std::vector<double> h, hu, hv;  // final state, [ny * nx]
  double mass_error = 0;          // relative, see the schema attribute
  long substeps = 0;
};

struct RunOptions {
  std::filesystem::path out;         // deckflow.h5-type output (empty: none)
  std::filesystem::path probes_csv;  // empty: none
  int field_every = 1;               // store fields every N-th output time
  int threads = 0;
  double max_output_gb = 0, max_memory_gb = 0;  // <= 0: no limit (the CLI's defaults: 4 and 8 GB)
};

ScenarioResult run_scenario(const Scenario& sc, const RunOptions& opt, const Provenance* prov = nullptr);


}  // namespace gw::deckflow
