// motion: thin executable over the gw_motion library.
#include <iostream>

#include "gw/cli_hydrostatics.h"
#include "gw/errors.h"
#include "gw/stage.h"

int main(int argc, char** argv) {
  gw::StageApp s("motion", "greenwater motion stage");
  s.app.require_subcommand(0);
  auto hydrostatics = gw::motion::add_hydrostatics_command(s.app);
  return gw::run_stage(s, argc, argv, [&]() -> int {
    if (hydrostatics->sub->parsed()) return gw::motion::run_hydrostatics(*hydrostatics, std::cout);
    throw gw::Error(gw::Exit::usage, "nothing to do (see motion --help)");
  });
}
