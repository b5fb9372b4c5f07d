// structcheck: thin executable over the gw_structcheck library.
#include "gw/errors.h"
#include "gw/stage.h"
#include "gw/structcheck/structcheck.h"

int main(int argc, char** argv) {
  gw::StageApp s("structcheck", "Plate and stiffener stresses of a stiffened panel under green-water pressure");
  gw::structcheck::Options o;
  double p = 0;
  std::string section, csv, loads, out;
  s.app.add_option("--section", section, "section file (data/structure/*.toml)")->required();
  auto* popt = s.app.add_option("--pressure-pa", p, "direct mode: uniform gauge pressure, Pa");
  s.app.add_option("--csv", csv, "direct mode: also write the lines as CSV with a header row");
  s.app.add_flag("--report-units", o.report_units, "direct mode: also print a Table 7 style line (MPa, MN-m)");
  s.app.add_option("--loads", loads, "loads mode: loads.h5 to check");
  s.app.add_option("--surface", o.surface, "loads mode: surface group (default: the section file's)");
  s.app.add_option("--out", out, "loads mode: structcheck.h5 to write");
  return gw::run_stage(s, argc, argv, [&]() -> int {
    o.section = section;
    if (popt->count() > 0) o.pressure_pa = p;
    o.csv = csv;
    o.loads = loads;
    o.out = out;
    o.command_line = s.command_line;
    return gw::structcheck::run(o);
  });
}
