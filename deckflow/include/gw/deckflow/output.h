// Collects what a run writes at each output time and writes it in the greenwater.deckflow
// schema (common/src/schemas/deckflow.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gw/deckflow/solver.h"
#include "gw/h5.h"

namespace gw::deckflow {

class Recorder {
 public:
  Recorder(const Solver& s, int field_every) : s_(s), every_(field_every < 1 ? 1 : field_every) {}
  // Call once per output time, after advance_to() (or at the start after reset_interval(true)).
  void record();
  // Writes /time, /grid, /fields, /surfaces, /budget, /validity and the root attributes.
  void write(h5::Writer& w, const std::string& case_name, const std::vector<std::string>& wall_panel_names) const;
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& field_times() const { return ft_; }
  double mass_error() const;

 private:
  const Solver& s_;
  int every_;
  std::vector<double> t_, ft_;
  std::vector<float> fh_, fhu_, fhv_;
  std::vector<double> deck_f_, wall_f_, wall_w_;
  std::vector<double> vol_, in_, out_, clip_, film_, maxd_, mingn_;
  std::vector<uint8_t> dex_, gnn_;
  std::vector<int32_t> subs_;
};

}  // namespace gw::deckflow
