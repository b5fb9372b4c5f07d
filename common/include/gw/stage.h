// What every stage executable shares: CLI11 app with -v/-q/--version, logging set-up,
// provenance of the run, and the mapping of typed exceptions to exit codes.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gw {

const char* version_string();  // git describe --dirty at build time

// Who made an output file, from what. Every writer stores it (see gw/h5.h).
struct Provenance {
  std::string tool;
  std::string version;
  std::string command_line;
  std::string created_utc;  // ISO 8601, e.g. 2026-12-13T09:01:02Z
  std::string host;
  std::vector<std::string> input_paths;
  std::vector<std::string> input_sha256;
  std::string resolved_inputs;  // TOML echo of every input value actually used

  static Provenance make(const std::string& tool, const std::string& command_line);
  void add_input(const std::filesystem::path& p);  // path + sha256 of its contents
};

struct StageApp {
  StageApp(std::string tool, const std::string& description);
  CLI::App app;
  std::string tool;
  int verbose = 0;
  bool quiet = false;
  std::string command_line;
  int verbosity() const { return quiet ? -1 : verbose; }
  Provenance provenance() const { return Provenance::make(tool, command_line); }
};

// Runs body() after parsing argv into s.app. Maps CLI11 errors to Exit::usage, gw::Error to
// its code, anything else to Exit::internal; prints one line "<tool>: error: <message>".
int run_stage(StageApp& s, int argc, char** argv, const std::function<int()>& body);

}  // namespace gw
