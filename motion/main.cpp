// motion: thin executable over the gw_motion library.
#include "gw/errors.h"
#include "gw/stage.h"

int main(int argc, char** argv) {
  gw::StageApp s("motion", "greenwater motion stage");
  s.app.require_subcommand(0);
  return gw::run_stage(s, argc, argv, [&]() -> int {
    throw gw::Error(gw::Exit::usage, "nothing to do (see motion --help)");
  });
}
