// Logging to stderr (spdlog) and progress reports for long runs.
#pragma once
#include <chrono>
#include <string>

#include <spdlog/spdlog.h>

namespace gw {

// verbosity: -1 quiet (warnings and errors), 0 info, 1 debug, >=2 trace.
void setup_logging(const std::string& tool, int verbosity);

// Logs "<what>: t = 12.0 / 1800.0 s (0.7 %), 35.1x real time, ETA 51 s" at most every
// `interval_s` of wall time, and once at finish().
class Progress {
 public:
  Progress(std::string what, double t_end, double interval_s = 5.0);
  void update(double t);
  void finish();

 private:
  std::string what_;
  double t_end_, interval_s_;
  std::chrono::steady_clock::time_point start_, last_;
  double t_ = 0.0;
};

}  // namespace gw
