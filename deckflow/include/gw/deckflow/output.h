// Collects what a run writes at each output time and writes it in the greenwater.deckflow
// schema (common/src/schemas/deckflow.cpp).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gw/deckflow/solver.h"
#include "gw/h5.h"

namespace gw::deckflow {

// Grid nodes of the deck surface for viewers, row-major [(ny + 1) * (nx + 1) * 3]: x, y of the
// node and z the mean bed of the deck cells around it; a node touching no deck cell takes the z
// of the nearest node that does (breadth-first), so the outline carries no spikes to z = 0.
std::vector<double> deck_node_xyz(const Domain& d);

// Writes "<h5>.xdmf" next to a deckflow file so that ParaView (its default Xdmf3 reader) shows
// /fields as an animation on the deck surface /grid/node_xyz: depth, discharges, the velocity
// vector and the static bed and mask (docs/deckflow.md, "Viewing in ParaView").
void write_xdmf(const std::filesystem::path& h5, const Domain& d, const std::vector<double>& field_times);

// Up-front size of a run (docs/deckflow.md, "Output size and memory"): the output file before
// compression (an upper bound: deflate shrinks the mostly dry fields and series) and the peak
// memory of the solver, the Recorder's buffers, the motion input and the write buffer.
struct RunSize {
  double output_bytes = 0, memory_bytes = 0;
  std::string detail;  // the main parts, for the message
};
RunSize estimate_run(const Domain& d, size_t n_time, int field_every, size_t n_edge_points);

// Refuses (BadInput naming the option, exit 3) a run whose estimate exceeds max_output_gb or
// max_memory_gb (<= 0: no limit), before any time step is computed.
void check_run_size(const RunSize& r, double max_output_gb, double max_memory_gb, const std::string& what);

class Recorder {
 public:
  // n_time: how many times record() will be called (0 if unknown). Every per-time buffer is
  // reserved once from it: a vector grown by push_back briefly holds its old and new storage,
  // which for a 30-minute ship run was gigabytes.
  Recorder(const Solver& s, int field_every, size_t n_time = 0);
  // Call once per output time, after advance_to() (or at the start after reset_interval(true)).
  void record();
  // Writes /time, /grid, /fields, /surfaces, /budget, /validity and the root attributes. The
  // panel series go out as f32 (schema greenwater.deckflow v3: pressure, and the walls' wetted
  // area), each value rounded once from the solver's double maxima.
  void write(h5::Writer& w, const std::string& case_name, const std::vector<std::string>& wall_panel_names) const;
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& field_times() const { return ft_; }
  double mass_error() const;

 private:
  const Solver& s_;
  int every_;
  // per output time, row-major [n_time, n_panel] for the panel maxima: the deck pressure as
  // stored (f32), the wall force and wetted area in double (rounded once on write)
  std::vector<double> t_, ft_;
  std::vector<float> fh_, fhu_, fhv_, deck_p_;
  std::vector<double> wall_f_, wall_w_;
  std::vector<double> vol_, in_, out_, clip_, film_, maxd_, mingn_;
  std::vector<uint8_t> dex_, gnn_;
  std::vector<int32_t> subs_;
};

}  // namespace gw::deckflow
