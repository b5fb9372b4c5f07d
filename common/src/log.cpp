#include "gw/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace gw {

void setup_logging(const std::string& tool, int verbosity) {
  spdlog::drop(tool);  // tests call stage run() functions more than once per process
  auto logger = spdlog::stderr_color_mt(tool);
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  if (verbosity < 0) spdlog::set_level(spdlog::level::warn);
  else if (verbosity == 0) spdlog::set_level(spdlog::level::info);
  else if (verbosity == 1) spdlog::set_level(spdlog::level::debug);
  else spdlog::set_level(spdlog::level::trace);
}

Progress::Progress(std::string what, double t_end, double interval_s)
    : what_(std::move(what)), t_end_(t_end), interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double t) {
  t_ = t;
  auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  double wall = std::chrono::duration<double>(now - start_).count();
  double rate = wall > 0 ? t / wall : 0.0;
  double eta = rate > 0 ? (t_end_ - t) / rate : 0.0;
  spdlog::info("{}: t = {:.1f} / {:.1f} s ({:.1f} %), {:.1f}x real time, ETA {:.0f} s", what_, t, t_end_,
               t_end_ > 0 ? 100.0 * t / t_end_ : 100.0, rate, eta);
}

void Progress::finish() {
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  spdlog::info("{}: done, {:.1f} s simulated in {:.2f} s wall ({:.1f}x real time)", what_, t_, wall,
               wall > 0 ? t_ / wall : 0.0);
}

}  // namespace gw
