// A check every reader of stored numbers shares: NaN or Inf in a dataset is a corrupt file,
// reported with the file, the dataset, the first bad index and the make target that rebuilds it.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gw/errors.h"

namespace gw {

inline void require_finite(const std::string& file, const std::string& dataset, const double* v, size_t n,
                           const std::string& rebuild = "") {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw BadFile(file, fmt::format("{}: non-finite value {} at flat index {}; expected finite numbers", dataset, v[i], i),
                    rebuild);
}

inline void require_finite(const std::string& file, const std::string& dataset, const std::vector<double>& v,
                           const std::string& rebuild = "") {
  require_finite(file, dataset, v.data(), v.size(), rebuild);
}

}  // namespace gw
