// The TOML case-file readers with their validation, as fuzz_toml and the regression test call
// them. fuzz_toml picks one by the first input byte (index into toml_readers).
#pragma once
#include <filesystem>

#include "gw/deckflow/scenario.h"
#include "gw/ship.h"
#include "gw/structcheck/structcheck.h"
#include "gw/study.h"

namespace gw::fuzz {

// A study is expanded against the shipped sea states (its own seastates_file lies beside it,
// where the fuzzer wrote nothing).
inline const SeaStateTable& shipped_seastates() {
  static const SeaStateTable t = load_seastates(GW_SOURCE_DIR "/data/seastates.toml");
  return t;
}

struct TomlReader {
  const char* kind;  // also the regression-test directory tests/data/fuzz/toml_<kind>
  const char* file;  // name the input is written under
  void (*read)(const std::filesystem::path&);
};

inline constexpr TomlReader toml_readers[] = {
    {"ship", "ship.toml", [](const std::filesystem::path& p) { (void)load_ship(p); }},
    {"study", "study.toml",
     [](const std::filesystem::path& p) { (void)expand_study(load_study(p), shipped_seastates()); }},
    {"seastates", "seastates.toml", [](const std::filesystem::path& p) { (void)load_seastates(p); }},
    {"scenario", "scenario.toml", [](const std::filesystem::path& p) { (void)deckflow::load_scenario(p); }},
    // A section names materials.toml and design_pressures.toml beside it: copies of the shipped ones.
    {"section", "section.toml", [](const std::filesystem::path& p) { (void)structcheck::load_section(p); }},
    {"materials", "fuzzed_materials.toml", [](const std::filesystem::path& p) { (void)structcheck::load_materials(p); }},
};
inline constexpr size_t n_toml_readers = sizeof toml_readers / sizeof toml_readers[0];

// Puts the shipped materials and design pressures into dir, for section files read there.
inline void section_neighbours(const std::filesystem::path& dir) {
  for (const char* f : {"materials.toml", "design_pressures.toml"})
    std::filesystem::copy_file(std::string(GW_SOURCE_DIR "/data/structure/") + f, dir / f,
                               std::filesystem::copy_options::overwrite_existing);
}

}  // namespace gw::fuzz
