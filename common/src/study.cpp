#include "gw/study.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "gw/config.h"
#include "gw/errors.h"
#include "gw/units.h"

namespace gw {

namespace {

// Strictly positive number (the cfg ranges are inclusive).
double positive(const cfg::Table& t, const std::string& key, const std::string& unit, double hi = cfg::inf) {
  if (!t.has(key)) t.fail(key, fmt::format("missing; expected a number > 0 {}", unit));
  const double v = t.number(key, -cfg::inf, cfg::inf, unit);
  if (!(v > 0) || v > hi)
    t.fail(key, fmt::format("{} is out of range; expected a number > 0{} {}", v,
                            std::isinf(hi) ? "" : fmt::format(" and <= {}", hi), unit));
  return v;
}

MotionModel motion_model(const cfg::Table& t, MotionModel def) {
  return t.choice("motion_model", {"nonlinear", "linear"}, std::string(to_string(def))) == "linear"
             ? MotionModel::linear
             : MotionModel::nonlinear;
}

SeaStateTable read_seastates(const cfg::CaseFile& f) {
  SeaStateTable tab;
  tab.source = f.path();
  const cfg::Table root = f.root();
  const auto rows = root.tables("sea_state");
  if (rows.empty()) root.fail("sea_state", "missing; expected at least one [[sea_state]] table");
  std::set<int> seen;
  for (const auto& r : rows) {
    SeaStateDef d;
    d.number = static_cast<int>(r.integer("number", 0, 9));
    if (!seen.insert(d.number).second) r.fail("number", fmt::format("sea state {} defined twice", d.number));
    d.hs_ft = positive(r, "hs_ft", "ft", 200);
    d.hs_m = units::ft_to_m(d.hs_ft);
    d.modal_period_s = positive(r, "modal_period_s", "s", 60);
    d.source = r.string_or("source", "");
    tab.states.push_back(d);
  }
  f.check_unknown();
  tab.resolved = f.resolved();
  return tab;
}

Study read_study(const cfg::CaseFile& f, const std::filesystem::path& base) {
  Study s;
  s.source = f.path();
  const cfg::Table root = f.root();
  s.seastates_file = base / root.string("seastates_file");
  s.duration_s = positive(root, "duration_s", "s", 86400);
  s.time_step_s = positive(root, "time_step_s", "s", 10);
  if (s.time_step_s > s.duration_s) root.fail("time_step_s", "expected a time step no longer than duration_s");
  s.threshold_per_30min = root.number("submergence_threshold_per_30min", 0, 1e6, "per 30 min");
  if (root.has("freeboard_offsets_m")) s.freeboard_offsets_m = root.numbers("freeboard_offsets_m", -100, 100, "m");
  s.speeds_kn = root.numbers("speeds_kn", 0, 60, "kn");
  s.headings_deg = root.numbers("headings_deg", -cfg::inf, cfg::inf, "deg");
  for (size_t i = 0; i < s.headings_deg.size(); ++i)
    if (!(s.headings_deg[i] >= 0 && s.headings_deg[i] < 360))
      root.fail("headings_deg", fmt::format("value {} ({}) is out of range; expected a number in [0, 360) deg", i,
                                            s.headings_deg[i]));
  if (root.has("seeds")) {
    if (root.has("seed")) root.fail("seeds", "either seed (one realisation) or seeds (an ensemble), not both");
    std::set<uint64_t> seen;
    for (double v : root.numbers("seeds", 0, 9007199254740991.0, "1")) {
      if (v != std::floor(v)) root.fail("seeds", fmt::format("{} is not a whole number", v));
      if (!seen.insert(static_cast<uint64_t>(v)).second) root.fail("seeds", fmt::format("seed {} listed twice", v));
      s.seeds.push_back(static_cast<uint64_t>(v));
    }
  } else {
    s.seed = static_cast<uint64_t>(root.integer("seed", 0, (int64_t{1} << 53) - 1));
  }
  s.seed_mode = root.choice("seed_mode", {"sea_state", "case"}, std::string("sea_state")) == "case"
                    ? SeedMode::per_case
                    : SeedMode::sea_state;
  s.motion_model = motion_model(root, MotionModel::nonlinear);
  s.deckflow_cases = root.choice("deckflow_cases", {"selected", "all"}, std::string("selected")) == "all"
                         ? DeckflowCases::all
                         : DeckflowCases::selected;
  if (auto h = root.table_opt("hydro")) {
    HydroSettings& x = s.hydro;
    x.n_omega = static_cast<int>(h->integer_or("n_omega", 0, 1, 1000));
    x.stations = static_cast<int>(h->integer_or("stations", 0, 4, 1000));
    x.girth = static_cast<int>(h->integer_or("girth", 0, 2, 200));
    if (h->has("omega_min_rad_s")) x.omega_min_rad_s = positive(*h, "omega_min_rad_s", "rad/s", 20);
    if (h->has("omega_max_rad_s")) x.omega_max_rad_s = positive(*h, "omega_max_rad_s", "rad/s", 20);
    const bool band = x.n_omega || x.omega_min_rad_s > 0 || x.omega_max_rad_s > 0;
    if (band && !(x.n_omega && x.omega_min_rad_s > 0 && x.omega_max_rad_s > 0))
      h->fail("n_omega", "n_omega, omega_min_rad_s and omega_max_rad_s given together (or none of them)");
    if (band && !(x.omega_max_rad_s > x.omega_min_rad_s))
      h->fail("omega_max_rad_s", "a frequency above omega_min_rad_s");
  }

  if (auto d = root.table_opt("deckflow")) s.deckflow.cells = static_cast<int>(d->integer_or("cells", 0, 16, 10000000));

  const cfg::Table syn = root.table("synthesis");
  SynthesisSettings& y = s.synthesis;
  y.shape = syn.choice("spectrum", {"bretschneider", "jonswap"}, std::string("bretschneider")) == "jonswap"
                ? sea::Shape::jonswap
                : sea::Shape::bretschneider;
  if (y.shape == sea::Shape::jonswap)
    y.jonswap_gamma = syn.number_or("jonswap_gamma", 3.3, 1, 10, "1");
  else if (syn.has("jonswap_gamma"))
    syn.fail("jonswap_gamma", "only allowed with spectrum = \"jonswap\"");
  y.spreading_s = syn.number_or("spreading_s", 0, 0, 500, "1");
  y.n_components = static_cast<int>(syn.integer_or("n_components", 200, 10, 20000));
  y.bins = syn.choice("bins", {"equal_energy", "equal_width"}, std::string("equal_energy")) == "equal_width"
               ? sea::Bins::equal_width
               : sea::Bins::equal_energy;
  y.amplitudes = syn.choice("amplitudes", {"deterministic", "rayleigh"}, std::string("deterministic")) == "rayleigh"
                     ? sea::Amplitudes::rayleigh
                     : sea::Amplitudes::deterministic;
  y.tail_fraction = syn.number_or("tail_fraction", 1e-4, 1e-8, 0.01, "1");
  if (syn.has("water_depth_m")) y.depth_m = positive(syn, "water_depth_m", "m");

  const auto ships = root.tables("ship");
  if (ships.empty()) root.fail("ship", "missing; expected at least one [[ship]] table");
  std::set<std::string> names;
  for (const auto& t : ships) {
    StudyShip sh;
    sh.name = t.string("name");
    bool ok = !sh.name.empty();
    for (char c : sh.name) ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'));
    if (!ok) t.fail("name", "'" + sh.name + "' is not a name of lower-case letters and digits");
    if (!names.insert(sh.name).second) t.fail("name", "ship '" + sh.name + "' listed twice");
    sh.ship_file = base / t.string("file");
    sh.motion_model = motion_model(t, s.motion_model);
    for (double v : t.numbers("sea_states", 0, 9, "1")) {
      if (v != std::floor(v)) t.fail("sea_states", fmt::format("{} is not a whole sea-state number", v));
      sh.sea_states.push_back(static_cast<int>(v));
    }
    if (t.has("ssc423_table4_incidents")) {
      const size_t want = sh.sea_states.size() * s.headings_deg.size() * s.speeds_kn.size();
      for (double v : t.numbers("ssc423_table4_incidents", 0, 1e6, "1")) {
        if (v != std::floor(v)) t.fail("ssc423_table4_incidents", fmt::format("{} is not a whole count", v));
        sh.published_incidents.push_back(static_cast<int>(v));
      }
      if (sh.published_incidents.size() != want)
        t.fail("ssc423_table4_incidents",
               fmt::format("has {} values; expected {} (sea states x headings x speeds, in that order)",
                           sh.published_incidents.size(), want));
    }
    s.ships.push_back(sh);
  }
  f.check_unknown();
  s.resolved = f.resolved();
  return s;
}

// Numbers in names: shortest round-trip form, '.' -> 'p', '-' -> 'm'.
std::string name_number(double v) {
  std::string s = fmt::format("{}", v);
  for (char& c : s) c = c == '.' ? 'p' : c == '-' ? 'm' : c;
  return s;
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

uint64_t derive_seed(uint64_t seed, uint64_t key) {
  uint64_t a = seed;
  uint64_t b = sea::splitmix64(a) ^ key;
  return sea::splitmix64(b) & ((uint64_t{1} << 53) - 1);
}

}  // namespace

const char* to_string(MotionModel m) { return m == MotionModel::linear ? "linear" : "nonlinear"; }
const char* to_string(DeckflowCases d) { return d == DeckflowCases::all ? "all" : "selected"; }

const SeaStateDef* SeaStateTable::find(int number) const {
  for (const auto& s : states)
    if (s.number == number) return &s;
  return nullptr;
}

SeaStateTable load_seastates(const std::filesystem::path& path) { return read_seastates(cfg::CaseFile::load(path)); }
SeaStateTable parse_seastates(const std::string& text, const std::string& name) {
  return read_seastates(cfg::CaseFile::parse(text, name));
}

Study load_study(const std::filesystem::path& path) {
  return read_study(cfg::CaseFile::load(path), path.parent_path());
}
Study parse_study(const std::string& text, const std::string& name) {
  return read_study(cfg::CaseFile::parse(text, name), "");
}

std::string case_name(const std::string& ship, int sea_state, double heading_deg, double speed_kn) {
  return fmt::format("{}_ss{}_h{}_u{}", ship, sea_state, name_number(heading_deg), name_number(speed_kn));
}

std::vector<StudyCase> expand_study(const Study& st, const SeaStateTable& tab) {
  std::vector<StudyCase> out;
  std::set<std::string> names;
  for (const auto& sh : st.ships) {
    size_t k_ship = 0;  // index into sh.published_incidents
    for (int ss : sh.sea_states) {
      const SeaStateDef* d = tab.find(ss);
      if (!d)
        throw BadInput(st.source.string(), "ship " + sh.name + ".sea_states",
                       fmt::format("sea state {} is not defined in {}", ss, tab.source.string()));
      for (double h : st.headings_deg) {
        for (double u : st.speeds_kn) {
          const std::string condition = case_name(sh.name, ss, h, u);
          const int published = sh.published_incidents.empty() ? -1 : sh.published_incidents[k_ship];
          ++k_ship;
          const std::vector<uint64_t> seeds = st.seeds.empty() ? std::vector<uint64_t>{st.seed} : st.seeds;
          for (uint64_t seed : seeds) {
            StudyCase c;
            c.condition = condition;
            c.name = st.seeds.empty() ? condition : fmt::format("{}_s{}", condition, seed);
            if (!names.insert(c.name).second)
              throw BadInput(st.source.string(), "ship " + sh.name, "case " + c.name + " appears twice");
            c.ship = sh.name;
            c.ship_file = sh.ship_file;
            c.sea_state = ss;
            c.hs_m = d->hs_m;
            c.modal_period_s = d->modal_period_s;
            c.speed_kn = u;
            c.speed_ms = units::kn_to_ms(u);
            c.heading_deg = h;
            c.heading_rad = units::deg_to_rad(h);
            c.duration_s = st.duration_s;
            c.time_step_s = st.time_step_s;
            c.n_steps = static_cast<int64_t>(std::floor(st.duration_s / st.time_step_s * (1 + 1e-12)));
            c.threshold_per_30min = st.threshold_per_30min;
            c.motion_model = sh.motion_model;
            c.published_incidents = published;
            // Per-case mode hashes the condition, not the name: with one seed the names agree.
            c.seed = st.seed_mode == SeedMode::sea_state ? derive_seed(seed, static_cast<uint64_t>(ss))
                                                         : derive_seed(seed, fnv1a(condition));
            const SynthesisSettings& y = st.synthesis;
            c.sea.spectrum.hs_m = c.hs_m;
            c.sea.spectrum.tp_s = c.modal_period_s;
            c.sea.spectrum.shape = y.shape;
            c.sea.spectrum.gamma = y.jonswap_gamma;
            c.sea.heading_rad = c.heading_rad;
            c.sea.spreading_s = y.spreading_s;
            c.sea.n_components = y.n_components;
            c.sea.bins = y.bins;
            c.sea.amplitudes = y.amplitudes;
            c.sea.tail_fraction = y.tail_fraction;
            c.sea.depth_m = y.depth_m;
            c.sea.speed_ms = c.speed_ms;
            c.sea.seed = c.seed;
            out.push_back(std::move(c));
          }
        }
      }
    }
  }
  return out;
}

StudyCase find_case(const Study& st, const SeaStateTable& tab, const std::string& name) {
  for (auto& c : expand_study(st, tab))
    if (c.name == name) return c;
  throw BadInput(st.source.string(), "--case", "'" + name + "' is not a case of this study");
}

}  // namespace gw
