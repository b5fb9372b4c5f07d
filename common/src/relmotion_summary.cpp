#include "gw/relmotion_summary.h"

#include <cmath>

#include "gw/errors.h"
#include "gw/h5.h"

namespace gw {

RelmotionSummary read_relmotion_summary(const std::filesystem::path& path) {
  h5::Reader r(path, "greenwater.relmotion");
  const std::string file = path.string(), rebuild = schema::find("greenwater.relmotion").make_target;
  auto one = [&](const std::string& ds, auto v) {
    if (v.size() != 1) throw BadFile(file, ds + ": expected a scalar", rebuild);
    return v[0];
  };
  auto finite = [&](const std::string& ds, double lo) {
    const double v = r.read_scalar(ds);
    if (!std::isfinite(v) || v < lo) throw BadFile(file, ds + ": expected a finite number >= " + std::to_string(lo), rebuild);
    return v;
  };
  RelmotionSummary s;
  s.incident_count = one("/summary/incident_count", r.read_i32("/summary/incident_count"));
  s.event_count = one("/summary/event_count", r.read_i32("/summary/event_count"));
  if (s.incident_count < 0) throw BadFile(file, "/summary/incident_count: expected a count >= 0", rebuild);
  if (s.event_count < 0) throw BadFile(file, "/summary/event_count: expected a count >= 0", rebuild);
  s.selected = one("/summary/selected", r.read_u8("/summary/selected")) != 0;
  s.incident_rate_per_30min = finite("/summary/incident_rate_per_30min", 0.0);
  s.threshold_per_30min = finite("/summary/threshold_per_30min", 0.0);
  s.duration_s = finite("/summary/duration_s", 0.0);
  s.max_exceedance = finite("/summary/max_exceedance", -INFINITY);
  return s;
}

}  // namespace gw
