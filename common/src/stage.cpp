#include "gw/stage.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include "gw/errors.h"
#include "gw/log.h"
#include "gw/sha256.h"

namespace gw {

Provenance Provenance::make(const std::string& tool, const std::string& command_line) {
  Provenance p;
  p.tool = tool;
  p.version = version_string();
  p.command_line = command_line;
  std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  p.created_utc = buf;
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  return p;
}

void Provenance::add_input(const std::filesystem::path& path) {
  input_paths.push_back(path.string());
  input_sha256.push_back(sha256_file(path));
}

StageApp::StageApp(std::string tool_, const std::string& description)
    : app(description, tool_), tool(std::move(tool_)) {
  app.set_version_flag("--version", std::string(tool) + " (greenwater) " + version_string());
  app.add_flag("-v,--verbose", verbose, "More log output (repeat for trace)");
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors");
  // Sub-commands (created later) inherit this: -v/-q also work after the sub-command name.
  app.fallthrough();
}

namespace {
std::string join_argv(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    std::string a = argv[i];
    bool plain = !a.empty() && a.find_first_of(" \t'\"\\$") == std::string::npos;
    s += plain ? a : "'" + a + "'";
  }
  return s;
}
}  // namespace

int run_stage(StageApp& s, int argc, char** argv, const std::function<int()>& body) {
  s.command_line = join_argv(argc, argv);
  try {
    s.app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return s.app.exit(e);  // --help: prints usage, exit code 0 by design
  } catch (const CLI::CallForAllHelp& e) {
    return s.app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return s.app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see %s --help)\n", s.tool.c_str(), e.what(), s.tool.c_str());
    return static_cast<int>(Exit::usage);
  }
  try {
    setup_logging(s.tool, s.verbosity());
    int rc = body();
    spdlog::default_logger()->flush();
    return rc;
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: error: %s\n", s.tool.c_str(), e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: internal error: %s\n", s.tool.c_str(), e.what());
    return static_cast<int>(Exit::internal);
  }
}

}  // namespace gw
