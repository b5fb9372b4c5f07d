// Shared helpers of the deckflow tests.
#pragma once
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "gw/deckflow/scenario.h"

namespace dftest {

inline std::filesystem::path tmp_dir() {
  auto p = std::filesystem::path(GW_BINARY_DIR) / "tmp_deckflow";
  std::filesystem::create_directories(p);
  return p;
}

inline std::filesystem::path validation(const std::string& name) {
  return std::filesystem::path(GW_SOURCE_DIR) / "data" / "validation" / (name + ".toml");
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream i(p);
  return std::string(std::istreambuf_iterator<char>(i), {});
}

// A copy of a shipped scenario with `key = old` lines replaced (first match of each).
inline std::filesystem::path variant(const std::string& name, const std::string& tag,
                                     const std::vector<std::pair<std::string, std::string>>& repl) {
  std::string s = read_text(validation(name));
  for (auto& [from, to] : repl) {
    auto pos = s.find(from);
    if (pos == std::string::npos) throw std::runtime_error("variant: '" + from + "' not in " + name);
    s.replace(pos, from.size(), to);
  }
  auto p = tmp_dir() / (name + "_" + tag + ".toml");
  std::ofstream(p) << s;
  return p;
}

inline std::filesystem::path write_file(const std::string& name, const std::string& text) {
  auto p = tmp_dir() / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace dftest
