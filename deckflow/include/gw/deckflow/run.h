// Command line of the deckflow stage (main.cpp is a thin shell over this).
#pragma once
#include <string>

#include <CLI/CLI.hpp>

#include "gw/stage.h"

namespace gw::deckflow {

struct CliOptions {
  // field_every 0: ship runs about every 0.5 s of simulated time, scenarios every output time.
  CLI::App* scenario_cmd = nullptr;
  std::string scenario, out, probes_csv;  // deckflow scenario FILE --out X [--probes-csv F]
  std::string ship, motion;               // deckflow --ship SHIP.toml --motion motion.h5 --out deckflow.h5
  int threads = 0, field_every = 0, target_cells = 3000, order = 2;
  double cell_size = 0, cfl = 0.45, min_depth = 1e-4, max_depth = 0;
  double abort_depth = 0, abort_speed = 100;
  double max_output_gb = 4, max_memory_gb = 8;  // refuse larger runs up front (0: no limit)  // 0: ship default (docs/deckflow.md, "Numerical faults")
  long max_substeps = 200000;
};

void add_options(CLI::App& app, CliOptions& o);
int run(const CliOptions& o, Provenance prov);

}  // namespace gw::deckflow
