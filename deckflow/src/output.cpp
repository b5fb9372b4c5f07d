#include "gw/deckflow/output.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>

#include <fmt/format.h>

#include "gw/errors.h"

#include "gw/units.h"

namespace gw::deckflow {

namespace fs = std::filesystem;

std::vector<double> deck_node_xyz(const Domain& d) {
  const int mx = d.nx + 1, my = d.ny + 1;
  std::vector<double> xyz(size_t(mx) * my * 3, 0.0);
  std::vector<int> from(size_t(mx) * my, -1);  // the node whose z this node takes (itself: its own)
  std::deque<int> queue;
  for (int j = 0; j < my; ++j)
    for (int i = 0; i < mx; ++i) {
      const size_t n = size_t(j) * mx + i;
      xyz[3 * n] = d.x0 + i * d.dx, xyz[3 * n + 1] = d.y0 + j * d.dy;
      double z = 0;
      int count = 0;
      for (int jj = j - 1; jj <= j; ++jj)
        for (int ii = i - 1; ii <= i; ++ii)
          if (d.is_fluid(ii, jj)) z += d.zb[size_t(jj) * d.nx + ii], ++count;
      if (count) xyz[3 * n + 2] = z / count, from[n] = int(n), queue.push_back(int(n));
    }
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    const int i = n % mx, j = n / mx;
    const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto& q : nb) {
      if (q[0] < 0 || q[1] < 0 || q[0] >= mx || q[1] >= my) continue;
      const size_t m = size_t(q[1]) * mx + q[0];
      if (from[m] >= 0) continue;
      from[m] = from[size_t(n)];
      xyz[3 * m + 2] = xyz[3 * size_t(from[m]) + 2];
      queue.push_back(int(m));
    }
  }
  return xyz;
}

// XDMF 3 with the hyperslab in the HDF reference ("file:/path|start:stride:count:dims"): ParaView's
// default reader (Xdmf3ReaderS) skips attributes given as HyperSlab or Function items (their
// type is unknown before they are read), which left the previous sidecar without fields; the
// legacy "XDMF Reader" (xdmf2) does not read this form.
void write_xdmf(const fs::path& h5, const Domain& d, const std::vector<double>& times) {
  fs::path x = h5;
  x.replace_extension(".xdmf");
  fs::path tmp = x.string() + ".tmp";
  {
    std::ofstream o(tmp);
    if (!o) throw IoError(tmp.string(), "cannot write");
    const std::string f = h5.filename().string();
    const int nx = d.nx, ny = d.ny;
    const size_t nt = times.size();
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
      << "<Grid Name=\"deckflow\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (size_t k = 0; k < nt; ++k) {
      o << fmt::format("<Grid Name=\"t{}\" GridType=\"Uniform\">\n<Time Value=\"{:.17g}\"/>\n", k, times[k])
        << fmt::format("<Topology TopologyType=\"3DSMesh\" Dimensions=\"1 {} {}\"/>\n", ny + 1, nx + 1)
        << "<Geometry GeometryType=\"XYZ\">\n"
        << fmt::format("<DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/grid/node_xyz"
                       "</DataItem>\n</Geometry>\n",
                       size_t(ny + 1) * size_t(nx + 1), f);
      auto field = [&](const char* name, const char* type, const char* path, int ncomp) {
        const std::string c = ncomp > 1 ? fmt::format(" {}", ncomp) : "";
        o << fmt::format("<Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Cell\">\n", name, type)
          << fmt::format("<DataItem Dimensions=\"1 {} {}{}\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">"
                         "{}:{}|{} 0 0{}:1 1 1{}:1 {} {}{}:{} {} {}{}</DataItem>\n</Attribute>\n",
                         ny, nx, c, f, path, k, ncomp > 1 ? " 0" : "", ncomp > 1 ? " 1" : "", ny, nx, c, nt, ny, nx, c);
      };
      field("h", "Scalar", "/fields/h", 1);
      field("velocity", "Vector", "/fields/velocity", 3);
      field("hu", "Scalar", "/fields/hu", 1);
      field("hv", "Scalar", "/fields/hv", 1);
      o << "<Attribute Name=\"z_bed\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
        << fmt::format("<DataItem Dimensions=\"1 {} {}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/grid/z_bed"
                       "</DataItem>\n</Attribute>\n",
                       ny, nx, f)
        << "<Attribute Name=\"mask\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
        << fmt::format("<DataItem Dimensions=\"1 {} {}\" NumberType=\"UChar\" Precision=\"1\" Format=\"HDF\">{}:/grid/mask"
                       "</DataItem>\n</Attribute>\n</Grid>\n",
                       ny, nx, f);
    }
    o << "</Grid>\n</Domain>\n</Xdmf>\n";
    if (!o) throw IoError(tmp.string(), "write failed");
  }
  std::error_code ec;
  fs::rename(tmp, x, ec);
  if (ec) throw IoError(x.string(), "cannot rename from " + tmp.string());
}

RunSize estimate_run(const Domain& d, size_t n_time, int field_every, size_t n_edge_points) {
  const double nt = double(n_time), ncell = double(d.nx) * double(d.ny);
  const double nf = std::ceil(nt / double(std::max(1, field_every)));
  double ndeck = 0;
  for (uint8_t f : d.fluid) ndeck += f ? 1 : 0;
  const double nwall = double(d.wall_panels.size()), np = double(n_edge_points);
  const double f4 = 4, f8 = 8;
  // Output (schema version 3): fields h, hu, hv, velocity (3); the deck pressure; two wall
  // series (pressure, wetted area); the deck-edge relative elevation (f64) and submerged flag
  // (u8); body (12 f64) and budget/validity (about 10 f64) per time.
  const double fields = nf * ncell * 6 * f4, deck = nt * ndeck * f4, walls = nt * nwall * 2 * f4;
  const double edge = nt * np * (f8 + 1), per_time = nt * 22 * f8;
  RunSize r;
  r.output_bytes = fields + deck + walls + edge + per_time + ncell * 8 * f8;
  // Memory: the Recorder keeps the fields (3 f32), the deck pressure (f32) and the wall maxima
  // (2 f64); the motion input holds 8 f64 per time and point (relative elevation, water
  // velocity, relative velocity, interpolated forcing) and the write the largest f32 buffer
  // (velocity field or a wall series); the solver about 40 f64 per padded cell.
  const double rec = nf * ncell * 3 * f4 + nt * ndeck * f4 + nt * 2 * nwall * f8 + nt * 20 * f8;
  const double motion = nt * np * 8 * f8 + nt * 24 * f8;
  const double wbuf = std::max(nf * ncell * 3 * f4, nt * nwall * f4);
  const double solver = double(d.nx + 4) * double(d.ny + 4) * 40 * f8;
  r.memory_bytes = rec + motion + wbuf + solver;
  r.detail = fmt::format("{:.0f} times x {:.0f} deck cells, {:.0f} stored fields of {} x {} cells; output: fields "
                         "{:.3g} GB, deck pressure {:.3g} GB, wall series {:.3g} GB, deck-edge copies {:.3g} GB; "
                         "memory: recorded fields and maxima {:.3g} GB, motion input {:.3g} GB, write buffer {:.3g} GB",
                         nt, ndeck, nf, d.nx, d.ny, fields / 1e9, deck / 1e9, walls / 1e9, edge / 1e9, rec / 1e9,
                         motion / 1e9, wbuf / 1e9);
  return r;
}

void check_run_size(const RunSize& r, double max_output_gb, double max_memory_gb, const std::string& what) {
  const std::string hint = "coarsen the grid (--cells, --cell-size), store fewer fields (--field-every) or shorten the run";
  if (max_output_gb > 0 && r.output_bytes > max_output_gb * 1e9)
    throw BadInput("command line", "max-output-gb",
                   fmt::format("an output of at most {:.4g} GB: {} would write about {:.3g} GB before compression ({}); "
                               "raise --max-output-gb or {}",
                               max_output_gb, what, r.output_bytes / 1e9, r.detail, hint));
  if (max_memory_gb > 0 && r.memory_bytes > max_memory_gb * 1e9)
    throw BadInput("command line", "max-memory-gb",
                   fmt::format("a run in at most {:.4g} GB of memory: {} needs about {:.3g} GB ({}); raise "
                               "--max-memory-gb or {}",
                               max_memory_gb, what, r.memory_bytes / 1e9, r.detail, hint));
}

Recorder::Recorder(const Solver& s, int field_every, size_t n_time)
    : s_(s), every_(field_every < 1 ? 1 : field_every) {
  if (n_time == 0) return;
  const size_t ncell = size_t(s.domain().nx) * size_t(s.domain().ny);
  const size_t nfield = (n_time + size_t(every_) - 1) / size_t(every_);
  const size_t nwall = s.domain().wall_panels.size();
  t_.reserve(n_time);
  ft_.reserve(nfield);
  for (auto* v : {&fh_, &fhu_, &fhv_}) v->reserve(nfield * ncell);
  deck_p_.reserve(n_time * s.deck_cells().size());
  wall_f_.reserve(n_time * nwall);
  wall_w_.reserve(n_time * nwall);
  for (auto* v : {&vol_, &in_, &out_, &clip_, &film_, &maxd_, &mingn_}) v->reserve(n_time);
  dex_.reserve(n_time);
  gnn_.reserve(n_time);
  subs_.reserve(n_time);
}

void Recorder::record() {
  const Domain& d = s_.domain();
  const IntervalStats& st = s_.interval();
  if (t_.size() % size_t(every_) == 0) {
    ft_.push_back(s_.time());
    auto h = s_.h(), hu = s_.hu(), hv = s_.hv();
    for (size_t k = 0; k < h.size(); ++k) {
      fh_.push_back(float(h[k]));
      fhu_.push_back(float(hu[k]));
      fhv_.push_back(float(hv[k]));
    }
  }
  t_.push_back(s_.time());
  // Deck pressure = force / cell area, rounded once to f32 here (what the file stores): half the
  // memory of the double maxima and no second pass on write.
  const double A = d.dx * d.dy;
  for (double f : s_.deck_force_max()) deck_p_.push_back(float(f / A));
  wall_f_.insert(wall_f_.end(), s_.wall_force_max().begin(), s_.wall_force_max().end());
  wall_w_.insert(wall_w_.end(), s_.wall_wetted_at_max().begin(), s_.wall_wetted_at_max().end());
  vol_.push_back(s_.volume());
  in_.push_back(s_.inflow());
  out_.push_back(s_.outflow());
  clip_.push_back(s_.clipped());
  film_.push_back(s_.film());
  maxd_.push_back(st.max_depth);
  mingn_.push_back(st.min_gn);
  dex_.push_back(st.depth_exceeded ? 1 : 0);
  gnn_.push_back(st.gn_nonpositive ? 1 : 0);
  subs_.push_back(int32_t(st.substeps));
}

double Recorder::mass_error() const {
  if (vol_.empty()) return 0;
  const double v0 = s_.initial_volume();
  const double err = std::abs(vol_.back() - v0 - in_.back() + out_.back() + film_.back());
  const double scale = std::max({v0, in_.back(), vol_.back(), out_.back(), 1e-300});
  return err / scale;
}

void Recorder::write(h5::Writer& w, const std::string& case_name,
                     const std::vector<std::string>& wall_panel_names) const {
  const Domain& d = s_.domain();
  const hsize_t nt = t_.size(), nf = ft_.size(), nx = d.nx, ny = d.ny;
  w.write("/time", t_);
  std::vector<double> gx(d.nx), gy(d.ny);
  for (int i = 0; i < d.nx; ++i) gx[i] = d.xc(i);
  for (int j = 0; j < d.ny; ++j) gy[j] = d.yc(j);
  w.write("/grid/x", gx);
  w.write("/grid/y", gy);
  w.write("/grid/mask", d.fluid.data(), {ny, nx});
  w.write("/grid/z_bed", d.zb.data(), {ny, nx});
  w.write("/fields/time", ft_);
  w.write("/fields/h", fh_.data(), {nf, ny, nx}, true);
  w.write("/fields/hu", fhu_.data(), {nf, ny, nx}, true);
  w.write("/fields/hv", fhv_.data(), {nf, ny, nx}, true);
  w.write("/grid/node_xyz", deck_node_xyz(d).data(), {ny + 1, nx + 1, 3});
  // One f32 buffer serves the velocity field and then the wall panel series (each value the
  // double result rounded once).
  std::vector<float> buf(fh_.size() * 3);
  {
    // Velocity relative to the deck (u, v, 0) for viewers: hu/h, hv/h, 0 where no momentum is
    // carried (h <= h_min); the third component makes it a 3-vector ParaView can glyph. Below
    // 1 um/s it is round-off of a discharge that should be zero (hv ~ 1e-19 in a channel), which
    // is incompressible noise: written as 0 (the bed-block file's velocity 4.1 MB -> 0.95 MB).
    const double hmin = s_.params().h_min;
    auto vel = [](double x) { return std::abs(x) < 1e-6 ? 0.0f : float(x); };
    for (size_t c = 0; c < fh_.size(); ++c) {
      const bool moving = double(fh_[c]) > hmin;
      buf[3 * c] = moving ? vel(double(fhu_[c]) / double(fh_[c])) : 0.0f;
      buf[3 * c + 1] = moving ? vel(double(fhv_[c]) / double(fh_[c])) : 0.0f;
      buf[3 * c + 2] = 0.0f;
    }
    w.write("/fields/velocity", buf.data(), {nf, ny, nx, 3}, true);
  }
  auto series = [&](const std::string& path, size_t np, auto value) {
    buf.resize(nt * np);
    for (size_t k = 0; k < nt; ++k)
      for (size_t q = 0; q < np; ++q) buf[k * np + q] = float(value(k, q));
    w.write(path, buf.data(), {nt, np}, true);
  };
  {
    const size_t np = s_.deck_cells().size();
    const double A = d.dx * d.dy;
    std::vector<double> area(np, A), ctr(np * 3), nrm(np * 3, 0.0);
    for (size_t n = 0; n < np; ++n) {
      const int c = s_.deck_cells()[n];
      ctr[3 * n] = d.xc(c % d.nx), ctr[3 * n + 1] = d.yc(c / d.nx), ctr[3 * n + 2] = d.zb[c];
      nrm[3 * n + 2] = 1.0;
    }
    w.write("/surfaces/deck/panel_area", area);
    w.write("/surfaces/deck/panel_center", ctr.data(), {np, 3});
    w.write("/surfaces/deck/panel_normal", nrm.data(), {np, 3});
    w.write("/surfaces/deck/pressure", deck_p_.data(), {nt, np}, true);
    // Pressure only (schema version 3): the force is pressure x area and a wet cell is wetted
    // over its full area, so force, wetted area and pressure_wetted would repeat it (force alone
    // was a third of a ship run's file).
  }
  const size_t nw = d.wall_panels.size();
  for (size_t g = 1; g < d.groups.size(); ++g) {
    std::vector<size_t> idx;
    for (size_t n = 0; n < nw; ++n)
      if (d.wall_panels[n].group == int(g)) idx.push_back(n);
    if (idx.empty()) continue;
    const size_t np = idx.size();
    const std::string base = "/surfaces/" + d.groups[g] + "/";
    std::vector<double> area(np), ctr(np * 3), nrm(np * 3);
    std::vector<std::string> names;
    for (size_t q = 0; q < np; ++q) {
      const Panel& P = d.wall_panels[idx[q]];
      area[q] = P.length * P.height;
      for (int c = 0; c < 3; ++c) ctr[3 * q + c] = P.centre[c], nrm[3 * q + c] = P.normal[c];
      if (idx[q] < wall_panel_names.size()) names.push_back(wall_panel_names[idx[q]]);
    }
    w.write(base + "panel_area", area);
    w.write(base + "panel_center", ctr.data(), {np, 3});
    w.write(base + "panel_normal", nrm.data(), {np, 3});
    auto F = [&](size_t k, size_t q) { return wall_f_[k * nw + idx[q]]; };
    auto W = [&](size_t k, size_t q) { return wall_w_[k * nw + idx[q]]; };
    // Not force (pressure x area) nor pressure_wetted (force / wetted area): schema version 3.
    series(base + "pressure", np, [&](size_t k, size_t q) { return area[q] > 0 ? F(k, q) / area[q] : 0.0; });
    series(base + "wetted_area", np, W);
    if (names.size() == np) w.write(base + "panel_name", names);
  }
  w.write("/budget/volume", vol_);
  w.write("/budget/inflow", in_);
  w.write("/budget/outflow", out_);
  w.write("/budget/clipped", clip_);
  w.write("/budget/film_drained", film_);
  w.write("/validity/max_depth", maxd_);
  w.write("/validity/depth_exceeded", dex_.data(), {nt});
  w.write("/validity/min_gn", mingn_);
  w.write("/validity/gn_nonpositive", gnn_.data(), {nt});
  w.write("/validity/substeps", subs_);
  const Params& pr = s_.params();
  w.attr("/", "case", case_name);
  w.attr("/", "rho", d.rho);
  w.attr("/", "g", units::g);
  w.attr("/", "h_min", pr.h_min);
  w.attr("/", "h_valid_max", pr.h_valid_max);
  w.attr("/", "gn_floor", pr.gn_floor);
  w.attr("/", "cfl", pr.cfl);
  w.attr("/", "order", int64_t(pr.order));
  w.attr("/", "dx", d.dx);
  w.attr("/", "dy", d.dy);
  w.attr("/", "mass_error", mass_error());
}

}  // namespace gw::deckflow
