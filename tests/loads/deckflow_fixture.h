// Test helper: deckflow.h5 files for the loads tests carry the datasets loads reads; the
// deck-flow stage may require more of them in its schema. This fills every further required
// dataset with zeros of a consistent shape, so the synthetic files stay valid whatever the
// deckflow schema adds.
#pragma once
#include <cctype>
#include <map>
#include <string>
#include <vector>

#include "gw/h5.h"
#include "gw/schema.h"

namespace gw::testing {

inline void fill_required(h5::Writer& w, const std::vector<std::string>& written,
                          const std::map<std::string, hsize_t>& sizes,
                          const std::map<std::string, std::map<std::string, hsize_t>>& group_sizes) {
  const auto& s = w.file_schema();
  for (const auto& d : s.datasets) {
    if (d.optional) continue;
    bool done = false;
    for (const auto& p : written) done = done || schema::path_matches(d.path, p);
    if (done) continue;
    std::vector<std::string> groups = {""};
    if (d.path.find("{group}") != std::string::npos) {
      groups.clear();
      for (const auto& [g, m] : group_sizes) groups.push_back(g);
    }
    for (const auto& g : groups) {
      std::string path = d.path;
      for (size_t pos; (pos = path.find('{')) != std::string::npos;) {
        size_t close = path.find('}', pos);
        const std::string name = path.substr(pos + 1, close - pos - 1);
        path.replace(pos, close - pos + 1, name == "group" ? g : "x");
      }
      h5::Dims dims;
      if (d.dims != "scalar") {
        std::string t = d.dims.substr(1, d.dims.size() - 2);
        size_t a = 0;
        while (a <= t.size()) {
          size_t b = t.find(',', a);
          if (b == std::string::npos) b = t.size();
          std::string tok = t.substr(a, b - a);
          tok.erase(0, tok.find_first_not_of(' '));
          tok.erase(tok.find_last_not_of(' ') + 1);
          hsize_t n = 1;
          if (!tok.empty() && std::isdigit(static_cast<unsigned char>(tok[0]))) {
            n = std::stoull(tok);
          } else if (group_sizes.count(g) && group_sizes.at(g).count(tok)) {
            n = group_sizes.at(g).at(tok);
          } else if (sizes.count(tok)) {
            n = sizes.at(tok);
          }
          dims.push_back(n);
          a = b + 1;
        }
      }
      hsize_t total = 1;
      for (auto n : dims) total *= n;
      if (d.type == "f64") {
        std::vector<double> v(total, 0.0);
        w.write(path, v.data(), dims);
      } else if (d.type == "f32") {
        std::vector<float> v(total, 0.0f);
        w.write(path, v.data(), dims);
      } else if (d.type == "i32") {
        std::vector<int32_t> v(total, 0);
        w.write(path, v.data(), dims);
      } else if (d.type == "i64") {
        std::vector<int64_t> v(total, 0);
        w.write(path, v.data(), dims);
      } else if (d.type == "u8") {
        std::vector<uint8_t> v(total, 0);
        w.write(path, v.data(), dims);
      } else if (d.type == "str") {
        w.write(path, std::vector<std::string>(total, "x"));
      }
    }
  }
}

}  // namespace gw::testing
