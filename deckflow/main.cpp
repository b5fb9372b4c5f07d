// deckflow: thin executable over the gw_deckflow library.
#include "gw/deckflow/run.h"
#include "gw/errors.h"
#include "gw/stage.h"

int main(int argc, char** argv) {
  gw::StageApp s("deckflow", "greenwater deckflow stage: shallow-water flow on a moving deck (docs/deckflow.md)");
  gw::deckflow::CliOptions o;
  gw::deckflow::add_options(s.app, o);
  return gw::run_stage(s, argc, argv, [&]() -> int { return gw::deckflow::run(o, s.provenance()); });
}
