// Shared by the libFuzzer targets (docs/hardening.md): a private scratch directory per
// process, and the one policy every target checks. A reader given any bytes may only
//   - return normally, or
//   - throw gw::BadInput or gw::BadFile whose message names the file it was given.
// Anything else (another exception type or exit code, a message without the file, and of
// course any sanitizer report) is a finding: the target prints it and aborts, so libFuzzer
// stores the input under the artifact prefix.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include <spdlog/spdlog.h>

#include "gw/errors.h"

namespace gw::fuzz {

// /tmp/gw-fuzz-<pid>/ (libFuzzer's -fork and -jobs run several processes at once).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("gw-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("gw-fuzz-" + std::to_string(::getpid())), ec);
    });
    return d;
  }();
  return dir;
}

inline std::filesystem::path write_file(const std::string& name, const uint8_t* data, size_t size) {
  const auto p = scratch() / name;
  std::ofstream o(p, std::ios::binary | std::ios::trunc);
  o.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  o.close();
  if (!o) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p;
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "\n==fuzz finding== %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Runs f(); enforces the policy above. `file` is the name the message must contain.
template <class F>
void expect_clean(const std::string& file, F&& f) {
  try {
    f();
  } catch (const gw::Error& e) {
    const std::string msg = e.what();
    if (std::getenv("GW_FUZZ_VERBOSE")) std::fprintf(stderr, "fuzz: rejected: %s\n", msg.c_str());
    if (e.code() != gw::Exit::bad_input && e.code() != gw::Exit::bad_file)
      finding("gw::Error with exit code " + std::to_string(static_cast<int>(e.code())) + ": " + msg);
    if (msg.find(file) == std::string::npos) finding("error message does not name the file " + file + ": " + msg);
    if (msg.find('\n') != std::string::npos) finding("error message is not one line: " + msg);
  } catch (const std::exception& e) {
    finding(std::string("escaped std::exception (expected gw::BadInput or gw::BadFile): ") + e.what());
  } catch (...) {
    finding("escaped non-std exception");
  }
}

inline void quiet() { spdlog::set_level(spdlog::level::off); }

}  // namespace gw::fuzz
