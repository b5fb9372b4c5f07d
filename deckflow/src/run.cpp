#include "gw/deckflow/run.h"

#include <spdlog/spdlog.h>

#include "gw/deckflow/deck.h"
#include "gw/deckflow/scenario.h"
#include "gw/errors.h"
#include "gw/ship.h"

namespace gw::deckflow {

void add_options(CLI::App& app, CliOptions& o) {
  app.add_option("--ship", o.ship, "Ship file (data/ships/NAME.toml)");
  app.add_option("--motion", o.motion, "Motion file (greenwater.motion schema)");
  app.add_option("--out", o.out, "Output deckflow.h5 (an XDMF sidecar is written next to it)");
  app.add_option("--cell-size", o.cell_size, "Deck cell size in m (default: about --cells deck cells)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--cells", o.target_cells, "Target number of deck cells when --cell-size is not given")
      ->check(CLI::Range(16, 10000000));
  app.add_option("--cfl", o.cfl, "Courant number per stage (<= 0.5 for positivity)")->check(CLI::Range(0.01, 0.5));
  app.add_option("--order", o.order, "Spatial order, 1 or 2")->check(CLI::Range(1, 2));
  app.add_option("--min-depth", o.min_depth, "Minimum depth in m: shallower cells carry no momentum")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--max-depth", o.max_depth, "Shallow-water validity depth in m (default 1.4 cell sizes)")
      ->check(CLI::Range(0.0, 1e4));
  app.add_option("--abort-depth", o.abort_depth,
                 "Stop the run (exit 5) where the depth exceeds this, m (default: 10 x the larger of 1 m, the highest "
                 "sea above the deck edge in motion.h5 and the tallest wall)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--abort-speed", o.abort_speed, "Stop the run (exit 5) where the water speed exceeds this, m/s")
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str();
  app.add_option("--max-substeps", o.max_substeps, "Sub-steps allowed per motion step before failing (CFL not met)")
      ->check(CLI::Range(1L, 100000000L));
  app.add_option("--threads", o.threads, "OpenMP threads (0: default); results do not depend on it")
      ->check(CLI::Range(0, 1024));
  app.add_option("--field-every", o.field_every,
                 "Store h, hu, hv every N-th motion time (default: about every 0.5 s of simulated time, "
                 "N = round(0.5 s / mean motion step), at least 1)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--max-output-gb", o.max_output_gb,
                 "Refuse a run whose output would exceed this before compression, GB (0: no limit)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--max-memory-gb", o.max_memory_gb, "Refuse a run estimated to need more memory, GB (0: no limit)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  o.scenario_cmd = app.add_subcommand("scenario", "Run a validation scenario (data/validation/NAME.toml)");
  o.scenario_cmd->add_option("file", o.scenario, "Scenario file")->required();
  o.scenario_cmd->add_option("--out", o.out, "Output file (greenwater.deckflow schema)")->required();
  o.scenario_cmd->add_option("--probes-csv", o.probes_csv, "Probe time series as CSV (t, then one column per probe)");
  o.scenario_cmd->add_option("--threads", o.threads, "OpenMP threads (0: default)")->check(CLI::Range(0, 1024));
  o.scenario_cmd->add_option("--field-every", o.field_every, "Store fields every N-th output time (default 1)")
      ->check(CLI::Range(1, 1000000));
  o.scenario_cmd->add_option("--max-output-gb", o.max_output_gb, "Refuse a larger output (before compression), GB")
      ->check(CLI::Range(0.0, 1e6));
  o.scenario_cmd->add_option("--max-memory-gb", o.max_memory_gb, "Refuse a run needing more memory, GB")
      ->check(CLI::Range(0.0, 1e6));
}

int run(const CliOptions& o, Provenance prov) {
  if (o.scenario_cmd && o.scenario_cmd->parsed()) {
    Scenario sc = load_scenario(o.scenario);
    prov.tool = "deckflow scenario";
    prov.add_input(o.scenario);
    RunOptions ro;
    ro.out = o.out;
    ro.probes_csv = o.probes_csv;
    ro.threads = o.threads;
    ro.field_every = o.field_every > 0 ? o.field_every : 1;
    ro.max_output_gb = o.max_output_gb;
    ro.max_memory_gb = o.max_memory_gb;
    run_scenario(sc, ro, &prov);
    return 0;
  }
  if (o.ship.empty() || o.motion.empty() || o.out.empty())
    throw Error(Exit::usage, "need --ship SHIP.toml --motion motion.h5 --out deckflow.h5, or the scenario subcommand "
                             "(see deckflow --help)");
  Ship ship = load_ship(o.ship);
  prov.add_input(o.ship);
  prov.resolved_inputs = ship.resolved;
  DeckRunOptions ro;
  ro.grid.cell_size = o.cell_size;
  ro.grid.target_cells = o.target_cells;
  ro.grid.ship_file = o.ship;
  ro.params.cfl = o.cfl;
  ro.params.order = o.order;
  ro.params.h_min = o.min_depth;
  ro.params.h_valid_max = o.max_depth;
  ro.params.max_substeps = o.max_substeps;
  ro.params.h_abort = o.abort_depth > 0 ? o.abort_depth : no_crest;
  ro.params.u_abort = o.abort_speed;
  ro.params.threads = o.threads;
  ro.field_every = o.field_every;
  ro.out = o.out;
  ro.ship_name = ship.name;
  ro.max_output_gb = o.max_output_gb;
  ro.max_memory_gb = o.max_memory_gb;
  run_deck(ship.deck, o.motion, ro, prov);
  return 0;
}

}  // namespace gw::deckflow
