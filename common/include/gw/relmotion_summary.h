// The /summary group of relmotion.h5 (schema greenwater.relmotion): the case's selection for
// the deck-flow stages, read by gw-study --selection and relmotion table. One validating
// reader so both see the same checks.
#pragma once
#include <cstdint>
#include <filesystem>

namespace gw {

struct RelmotionSummary {
  int32_t incident_count = 0;
  int32_t event_count = 0;
  double incident_rate_per_30min = 0;
  double threshold_per_30min = 0;
  double duration_s = 0;
  double max_exceedance = 0;
  bool selected = false;
};

// BadFile naming the file and dataset for a missing, non-scalar or non-finite entry, or a
// negative count or duration.
RelmotionSummary read_relmotion_summary(const std::filesystem::path& path);

}  // namespace gw
