// structcheck: thin executable over the gw_structcheck library.
#include "gw/errors.h"
#include "gw/stage.h"

int main(int argc, char** argv) {
  gw::StageApp s("structcheck", "greenwater structcheck stage");
  s.app.require_subcommand(0);
  return gw::run_stage(s, argc, argv, [&]() -> int {
    throw gw::Error(gw::Exit::usage, "nothing to do (see structcheck --help)");
  });
}
