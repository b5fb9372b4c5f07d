// The study: sea-state definitions (data/seastates.toml, SSC-423 Table 3) and the run matrix
// (data/study.toml, SSC-423 §3.2, Tables 2 and 4), loaded through gw::cfg (unknown keys are
// errors, every value range-checked), and the matrix expanded into named cases.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gw/seastate.h"

namespace gw {

struct SeaStateDef {
  int number = 0;         // sea state number (NATO)
  double hs_ft = 0;       // as published
  double hs_m = 0;        // converted at load (units.h)
  double modal_period_s = 0;
  std::string source;
};

struct SeaStateTable {
  std::filesystem::path source;
  std::vector<SeaStateDef> states;  // in file order, numbers unique
  std::string resolved;             // echo of every value read
  // nullptr when absent.
  const SeaStateDef* find(int number) const;
};

SeaStateTable load_seastates(const std::filesystem::path& path);
SeaStateTable parse_seastates(const std::string& text, const std::string& name);  // for tests

// How every case's irregular sea is synthesised (gw::sea::SeaParams without the case values).
struct SynthesisSettings {
  sea::Shape shape = sea::Shape::bretschneider;
  double jonswap_gamma = 3.3;
  double spreading_s = 0;  // 0 = long-crested (SSC-423)
  int n_components = 200;
  sea::Bins bins = sea::Bins::equal_energy;
  sea::Amplitudes amplitudes = sea::Amplitudes::deterministic;
  double tail_fraction = 1e-4;
  double depth_m = sea::deep;
};

// How `motion.h5` of every case is made (the study key motion_model): `motion run`, the
// time-domain solver, or `motion linear`, RAO superposition. The linear motions are made for
// every case either way (motion_linear.h5), for the side-by-side Table 4.
enum class MotionModel { nonlinear, linear };
const char* to_string(MotionModel m);

// Which cases go on from relmotion to deckflow, loads and structcheck (deckflow_cases):
// those reaching the submergence threshold (SSC-423 §3.2), or every case.
enum class DeckflowCases { selected, all };
const char* to_string(DeckflowCases d);

// Resolution of every ship's `motion hydro` run ([hydro]; 0 = motion hydro's own default).
struct HydroSettings {
  int n_omega = 0, stations = 0, girth = 0;
  double omega_min_rad_s = 0, omega_max_rad_s = 0;
  bool any() const { return n_omega || stations || girth || omega_min_rad_s > 0 || omega_max_rad_s > 0; }
};

// Resolution of every case's deckflow run ([deckflow]; 0 = deckflow's own default, about 3000
// deck cells; docs/deckflow.md, "Grid convergence on the study's cases").
struct DeckflowSettings {
  int cells = 0;
};

struct StudyShip {
  std::string name;                 // case-name prefix, [a-z0-9]+
  std::filesystem::path ship_file;  // resolved against the study file's directory
  std::vector<int> sea_states;
  MotionModel motion_model = MotionModel::nonlinear;  // the study's, unless the ship table sets its own
  // SSC-423 Table 4 "green water incidents" for this ship, in case order (sea state, heading,
  // speed as listed); empty when not given. For comparison only, never an input.
  std::vector<int> published_incidents;
};

enum class SeedMode {
  sea_state,  // one wave realisation per sea state, shared by every ship, speed and heading
  per_case,   // a separate realisation for every case (from the case name)
};

struct Study {
  std::filesystem::path source;
  std::filesystem::path seastates_file;  // resolved against the study file's directory
  std::vector<StudyShip> ships;
  std::vector<double> speeds_kn;
  std::vector<double> headings_deg;  // each in [0, 360)
  double duration_s = 0;
  double time_step_s = 0;
  double threshold_per_30min = 0;  // submergence rate below which a case is not processed further
  std::vector<double> freeboard_offsets_m;  // relmotion's freeboard sensitivity (empty: none)
  uint64_t seed = 0;
  // Ensembles: `seeds = [...]` instead of `seed` runs every case once per seed, as its own chain
  // named <case>_s<seed> (empty: one realisation per case from `seed`).
  std::vector<uint64_t> seeds;
  SeedMode seed_mode = SeedMode::sea_state;
  MotionModel motion_model = MotionModel::nonlinear;
  DeckflowCases deckflow_cases = DeckflowCases::selected;
  SynthesisSettings synthesis;
  HydroSettings hydro;
  DeckflowSettings deckflow;
  std::string resolved;
};

Study load_study(const std::filesystem::path& path);
Study parse_study(const std::string& text, const std::string& name);  // for tests; paths relative to cwd

struct StudyCase {
  std::string name;  // <ship>_ss<N>_h<heading deg>_u<speed kn>, e.g. cg47_ss7_h150_u18; + _s<seed> in ensembles
  std::string condition;  // the name without the seed suffix: the seeds of one condition share it
  std::string ship;
  std::filesystem::path ship_file;
  int sea_state = 0;
  double hs_m = 0, modal_period_s = 0;
  double speed_kn = 0, speed_ms = 0;
  double heading_deg = 0, heading_rad = 0;
  double duration_s = 0, time_step_s = 0;
  int64_t n_steps = 0;  // floor(duration / time step): 10588 for 1800 s at 0.17 s
  double threshold_per_30min = 0;
  uint64_t seed = 0;    // < 2^53 (exact as a double)
  int published_incidents = -1;  // SSC-423 Table 4 count, -1 if none
  MotionModel motion_model = MotionModel::nonlinear;
  sea::SeaParams sea;   // ready for gw::sea::Sea
};

// Stable name: numbers printed without trailing zeros, '.' -> 'p' (h157p5).
std::string case_name(const std::string& ship, int sea_state, double heading_deg, double speed_kn);
// Ships in file order, then sea state, heading, speed (then seed) as listed. Sea states missing from the
// table -> BadInput naming the study file.
std::vector<StudyCase> expand_study(const Study& study, const SeaStateTable& seastates);
// The case of that name; BadInput naming the study file and --case when there is none.
StudyCase find_case(const Study& study, const SeaStateTable& seastates, const std::string& name);

}  // namespace gw
