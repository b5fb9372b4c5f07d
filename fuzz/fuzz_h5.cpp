// libFuzzer target for the typed HDF5 readers, structure-aware: the input does not hold HDF5
// bytes but the choices from which a file is built with the HDF5 library - which reader
// (first byte), the schema name and version, for every dataset of the schema whether it is
// there, its type, its dims (the schema's symbolic dims, one size per symbol, sometimes
// perturbed) and its values (raw bytes, a ramp, or special values), and the root attributes.
// So the fuzzer spends its time in our checks (dims, ranks, types, finiteness, ordering)
// rather than in the HDF5 library's own parser, which fuzz_h5_raw exercises.
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <cmath>
#include <limits>
#include <map>

#include "gw/h5.h"
#include "gw/schema.h"
#include "h5_readers.h"

namespace {

using gw::h5::Dims;

hid_t file_type(const std::string& t) {
  if (t == "f32") return H5T_NATIVE_FLOAT;
  if (t == "i32") return H5T_NATIVE_INT32;
  if (t == "i64") return H5T_NATIVE_INT64;
  if (t == "u8") return H5T_NATIVE_UINT8;
  return H5T_NATIVE_DOUBLE;
}

const char* const type_names[] = {"f64", "f32", "i32", "i64", "u8", "str"};

struct Builder {
  FuzzedDataProvider& in;
  hid_t file;
  std::map<std::string, hsize_t> sizes;  // symbolic dim -> size, shared by all datasets

  hsize_t size_of(const std::string& sym) {
    auto it = sizes.find(sym);
    if (it != sizes.end()) return it->second;
    // Mostly small, so an execution stays cheap; sometimes 0 and 1, the edge cases.
    const hsize_t n = in.ConsumeIntegralInRange<hsize_t>(0, 12);
    sizes[sym] = n;
    return n;
  }

  // "[n_time, 3]" -> {size(n_time), 3}; "scalar" -> {}.
  Dims dims_of(const std::string& spec) {
    Dims d;
    if (spec == "scalar") return d;
    size_t i = spec.find('[');
    while (i != std::string::npos && i + 1 < spec.size()) {
      size_t j = spec.find_first_of(",]", i + 1);
      if (j == std::string::npos) break;
      std::string tok = spec.substr(i + 1, j - i - 1);
      tok.erase(0, tok.find_first_not_of(' '));
      tok.erase(tok.find_last_not_of(' ') + 1);
      if (!tok.empty() && std::isdigit(static_cast<unsigned char>(tok[0]))) d.push_back(std::stoull(tok));
      else d.push_back(size_of(tok));
      i = spec[j] == ',' ? j : std::string::npos;
    }
    return d;
  }

  void groups_for(const std::string& path) {
    for (size_t p = path.find('/', 1); p != std::string::npos; p = path.find('/', p + 1)) {
      const std::string g = path.substr(0, p);
      if (H5Lexists(file, g.c_str(), H5P_DEFAULT) <= 0) H5Gclose(H5Gcreate2(file, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    }
  }

  // Values as doubles; written through HDF5's conversion to the file type.
  std::vector<double> values(size_t n) {
    std::vector<double> v(n);
    switch (in.ConsumeIntegralInRange(0, 4)) {
      case 0: {  // increasing ramp (time, frequencies), the common valid case
        const double a = in.ConsumeFloatingPointInRange(-10.0, 10.0), s = in.ConsumeFloatingPointInRange(1e-3, 2.0);
        for (size_t k = 0; k < n; ++k) v[k] = a + s * double(k);
        break;
      }
      case 1: {  // small plausible numbers
        for (auto& x : v) x = in.ConsumeFloatingPointInRange(-5.0, 5.0);
        break;
      }
      case 2: {  // anything, NaN and infinities included
        for (auto& x : v) x = in.ConsumeFloatingPoint<double>();
        break;
      }
      case 3: {  // one special value somewhere in a ramp
        const double sp[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 0.0, -1.0, 1e308, -1e308, 1e-310};
        for (size_t k = 0; k < n; ++k) v[k] = double(k) * 0.5 + 0.1;
        if (n) v[in.ConsumeIntegralInRange<size_t>(0, n - 1)] = sp[in.ConsumeIntegralInRange<size_t>(0, 7)];
        break;
      }
      default: {  // small integers (counts, sides, flags)
        for (auto& x : v) x = double(in.ConsumeIntegralInRange(-2, 3));
        break;
      }
    }
    return v;
  }

  void dataset(const std::string& path, std::string type, Dims d) {
    groups_for(path);
    const hid_t space = d.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(d.size()), d.data(), nullptr);
    hsize_t n = 1;
    for (auto x : d) n *= x;
    if (type == "str") {
      hid_t t = H5Tcopy(H5T_C_S1);
      H5Tset_size(t, H5T_VARIABLE);
      H5Tset_cset(t, H5T_CSET_UTF8);
      std::vector<std::string> s(n);
      std::vector<const char*> p(n);
      for (size_t k = 0; k < n; ++k) p[k] = (s[k] = in.ConsumeRandomLengthString(16)).c_str();
      hid_t ds = H5Dcreate2(file, path.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      if (ds >= 0 && n) H5Dwrite(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data());
      if (ds >= 0) H5Dclose(ds);
      H5Tclose(t);
    } else {
      std::vector<double> v = values(n);
      hid_t ds = H5Dcreate2(file, path.c_str(), file_type(type), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      // Out-of-range conversions (NaN to an integer) are HDF5's business: it clips or fails.
      if (ds >= 0 && n) H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
      if (ds >= 0) H5Dclose(ds);
    }
    H5Sclose(space);
  }

  void attr_num(const char* name, double v, hid_t type) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) H5Awrite(a, H5T_NATIVE_DOUBLE, &v), H5Aclose(a);
    H5Sclose(space);
  }
  void attr_str(const char* name, const std::string& v, hsize_t count) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, std::max<size_t>(1, v.size()));
    const hid_t space = count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr);
    const hid_t a = H5Acreate2(file, name, t, space, H5P_DEFAULT, H5P_DEFAULT);
    std::string buf = v;
    buf.resize(std::max<size_t>(1, v.size()) * count, 'x');
    if (a >= 0) H5Awrite(a, t, buf.data()), H5Aclose(a);
    H5Sclose(space);
    H5Tclose(t);
  }
};

void build(FuzzedDataProvider& in, const std::filesystem::path& path, const gw::schema::FileSchema& want) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) gw::fuzz::finding("cannot create " + path.string());
  Builder b{in, f, {}};
  // Root attributes: schema name (sometimes another file's, sometimes an array), version.
  const auto& all = gw::schema::all();
  const int how = in.ConsumeIntegralInRange(0, 15);
  const std::string name = how == 0 ? all[in.ConsumeIntegralInRange<size_t>(0, all.size() - 1)].name : want.name;
  if (how != 1) b.attr_str("schema", name, how == 2 ? 3 : 1);
  if (how != 3) {
    const double v = how == 4 ? in.ConsumeFloatingPoint<double>() : double(want.version - in.ConsumeIntegralInRange(0, 1));
    b.attr_num("schema_version", v, how == 5 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64);
  }
  for (const auto& a : want.attributes) {
    if (a.object != "/" || in.ConsumeIntegralInRange(0, 7) == 0) continue;
    if (a.type == "str") b.attr_str(a.name.c_str(), in.ConsumeRandomLengthString(12), in.ConsumeIntegralInRange(0, 7) == 0 ? 2 : 1);
    else b.attr_num(a.name.c_str(), in.ConsumeIntegralInRange(0, 3) ? in.ConsumeFloatingPointInRange(0.1, 2000.0)
                                                                    : in.ConsumeFloatingPoint<double>(),
                    H5T_NATIVE_DOUBLE);
  }
  // Datasets of the schema; a wildcard component gets a registered name, sometimes two, or a foreign one.
  const auto& groups = gw::schema::surface_group_names();
  const std::string g1 = groups[in.ConsumeIntegralInRange<size_t>(0, groups.size() - 1)];
  const std::string g2 = in.ConsumeBool() ? groups[in.ConsumeIntegralInRange<size_t>(0, groups.size() - 1)]
                                          : std::string(in.ConsumeBool() ? "no_such_group" : "");
  for (const auto& d : want.datasets) {
    std::vector<std::string> paths;
    const size_t w0 = d.path.find('{');
    if (w0 == std::string::npos) paths = {d.path};
    else {
      const size_t w1 = d.path.find('}', w0);
      for (const auto& g : {g1, g2})
        if (!g.empty()) paths.push_back(d.path.substr(0, w0) + g + d.path.substr(w1 + 1));
    }
    for (const auto& p : paths) {
      if (H5Lexists(f, p.c_str(), H5P_DEFAULT) > 0) continue;
      const int act = in.ConsumeIntegralInRange(0, 15);
      if (act == 0) continue;  // missing
      Dims dims = b.dims_of(d.dims);
      std::string type = d.type;
      if (act == 1 && !dims.empty()) dims[in.ConsumeIntegralInRange<size_t>(0, dims.size() - 1)] += 1;
      if (act == 2 && !dims.empty()) dims.pop_back();
      if (act == 3) dims.push_back(2);
      if (act == 4) type = type_names[in.ConsumeIntegralInRange(0, 5)];
      if (act == 5) {  // a group where a dataset belongs
        b.groups_for(p + "/x");
        continue;
      }
      hsize_t n = 1;
      for (auto x : dims) n *= x;
      if (n > 4096) continue;  // keep an execution cheap
      b.dataset(p, type, dims);
    }
  }
  H5Fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  gw::fuzz::quiet();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const auto& r = gw::fuzz::h5_readers[data[0] % gw::fuzz::n_h5_readers];
  FuzzedDataProvider in(data + 1, size - 1);
  const std::string name = "input.h5";
  const auto path = gw::fuzz::scratch() / name;
  build(in, path, gw::schema::find(r.schema));
  // GW_FUZZ_KEEP=FILE (with a single input): keep the built file, e.g. as a regression case.
  if (const char* keep = std::getenv("GW_FUZZ_KEEP"))
    std::filesystem::copy_file(path, keep, std::filesystem::copy_options::overwrite_existing);
  gw::fuzz::expect_clean(name, [&] { r.read(path); });
  return 0;
}
