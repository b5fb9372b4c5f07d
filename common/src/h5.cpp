#include "gw/h5.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <system_error>

#include "gw/errors.h"

namespace gw::h5 {

namespace fs = std::filesystem;

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

namespace {

// HDF5 prints its own error stack by default; we report errors ourselves.
struct QuietHdf5 {
  QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const QuietHdf5 quiet_hdf5;

void write_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<size_t>(1, value.size()));
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle a(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a) throw InternalError("cannot create attribute " + name);
  std::string v = value.empty() ? std::string(1, '\0') : value;
  H5Awrite(a.get(), type.get(), v.data());
}

void write_string_array_attr(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  std::vector<const char*> ptrs;
  for (auto& s : values) ptrs.push_back(s.c_str());
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  hsize_t n = values.size();
  Handle space(n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL), H5Sclose);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle a(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (n) H5Awrite(a.get(), type.get(), ptrs.data());
}

bool link_exists(hid_t file, const std::string& path) {
  if (path == "/") return true;
  // Check every prefix: H5Lexists fails on a missing intermediate group.
  size_t pos = 0;
  while ((pos = path.find('/', pos + 1)) != std::string::npos) {
    if (H5Lexists(file, path.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0;
}

Handle open_object(hid_t file, const std::string& path) {
  if (path == "/") return Handle(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
  if (!link_exists(file, path)) return {};
  return Handle(H5Oopen(file, path.c_str(), H5P_DEFAULT), H5Oclose);
}

}  // namespace

Writer::Writer(const fs::path& final_path, const std::string& schema_name, const Provenance& prov)
    : final_(final_path), tmp_(final_path.string() + ".tmp"), schema_(&schema::find(schema_name)) {
  if (final_.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(final_.parent_path(), ec);
  }
  file_ = Handle(H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file_) throw IoError(tmp_.string(), "cannot create HDF5 file");
  hid_t root = file_.get();
  write_string_attr(root, "schema", schema_->name);
  attr("/", "schema_version", static_cast<int64_t>(schema_->version));
  write_string_attr(root, "tool", prov.tool);
  write_string_attr(root, "tool_version", prov.version);
  write_string_attr(root, "command_line", prov.command_line);
  write_string_attr(root, "created_utc", prov.created_utc);
  write_string_attr(root, "host", prov.host);
  write_string_array_attr(root, "input_paths", prov.input_paths);
  write_string_array_attr(root, "input_sha256", prov.input_sha256);
  write_string_attr(root, "resolved_inputs", prov.resolved_inputs);
  write_string_attr(root, "conventions", "SI units; row-major (C order) arrays; frames per dataset attribute "
                                         "'frame', see docs/conventions.md");
}

Writer::~Writer() {
  if (!committed_) {
    file_.reset();
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void Writer::ensure_groups(const std::string& path) {
  size_t pos = 0;
  while ((pos = path.find('/', pos + 1)) != std::string::npos) {
    std::string g = path.substr(0, pos);
    if (H5Lexists(file_.get(), g.c_str(), H5P_DEFAULT) <= 0) {
      Handle h(H5Gcreate2(file_.get(), g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      if (!h) throw IoError(tmp_.string(), "cannot create group " + g);
    }
  }
}

void Writer::describe(hid_t obj, const schema::Dataset& spec) {
  write_string_attr(obj, "units", spec.units);
  write_string_attr(obj, "dims", spec.dims);
  write_string_attr(obj, "frame", spec.frame);
  write_string_attr(obj, "description", spec.description);
}

void Writer::write_raw(const std::string& path, hid_t mem_type, const void* data, const Dims& dims, bool compress,
                       const char* type_name) {
  const schema::Dataset* spec = schema::match(*schema_, path);
  if (!spec) throw InternalError("dataset " + path + " is not in schema " + schema_->name);
  if (spec->type != type_name)
    throw InternalError("dataset " + path + " written as " + type_name + ", schema says " + spec->type);
  ensure_groups(path);
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(dims.size()), dims.data(), nullptr),
               H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  if (compress && !dims.empty() && total > 0) {
    // Chunk: whole trailing dims, leading dim cut so a chunk is about 256 KiB.
    Dims chunk = dims;
    size_t elem = H5Tget_size(mem_type);
    hsize_t inner = total / std::max<hsize_t>(1, dims[0]);
    hsize_t lead = std::max<hsize_t>(1, (256 * 1024) / std::max<hsize_t>(1, inner * elem));
    chunk[0] = std::min(dims[0], lead);
    for (auto& c : chunk) c = std::max<hsize_t>(1, c);
    H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 4);
  }
  Handle ds(H5Dcreate2(file_.get(), path.c_str(), mem_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds) throw IoError(tmp_.string(), "cannot create dataset " + path);
  if (total > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw IoError(tmp_.string(), "cannot write dataset " + path);
  describe(ds.get(), *spec);
  written_.push_back(path);
}

void Writer::write(const std::string& p, const double* d, const Dims& dims, bool c) {
  write_raw(p, H5T_NATIVE_DOUBLE, d, dims, c, "f64");
}
void Writer::write(const std::string& p, const float* d, const Dims& dims, bool c) {
  write_raw(p, H5T_NATIVE_FLOAT, d, dims, c, "f32");
}
void Writer::write(const std::string& p, const int32_t* d, const Dims& dims, bool c) {
  write_raw(p, H5T_NATIVE_INT32, d, dims, c, "i32");
}
void Writer::write(const std::string& p, const int64_t* d, const Dims& dims, bool c) {
  write_raw(p, H5T_NATIVE_INT64, d, dims, c, "i64");
}
void Writer::write(const std::string& p, const uint8_t* d, const Dims& dims, bool c) {
  write_raw(p, H5T_NATIVE_UINT8, d, dims, c, "u8");
}
void Writer::write_scalar(const std::string& p, double v) { write_raw(p, H5T_NATIVE_DOUBLE, &v, {}, false, "f64"); }

void Writer::write(const std::string& path, const std::vector<std::string>& v) {
  const schema::Dataset* spec = schema::match(*schema_, path);
  if (!spec || spec->type != "str") throw InternalError("string dataset " + path + " not in schema " + schema_->name);
  ensure_groups(path);
  std::vector<const char*> ptrs;
  for (auto& s : v) ptrs.push_back(s.c_str());
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle ds(H5Dcreate2(file_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Dclose);
  if (!ds) throw IoError(tmp_.string(), "cannot create dataset " + path);
  if (n) H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
  describe(ds.get(), *spec);
  written_.push_back(path);
}

void Writer::write_string(const std::string& path, const std::string& v) {
  const schema::Dataset* spec = schema::match(*schema_, path);
  if (!spec || spec->type != "str") throw InternalError("string dataset " + path + " not in schema " + schema_->name);
  ensure_groups(path);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle ds(H5Dcreate2(file_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Dclose);
  const char* p = v.c_str();
  H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p);
  describe(ds.get(), *spec);
  written_.push_back(path);
}

void Writer::attr(const std::string& object, const std::string& name, double v) {
  Handle o = open_object(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(o.get(), name.c_str()) > 0) H5Adelete(o.get(), name.c_str());
  Handle a(H5Acreate2(o.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &v);
}
void Writer::attr(const std::string& object, const std::string& name, int64_t v) {
  Handle o = open_object(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(o.get(), name.c_str()) > 0) H5Adelete(o.get(), name.c_str());
  Handle a(H5Acreate2(o.get(), name.c_str(), H5T_NATIVE_INT64, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a.get(), H5T_NATIVE_INT64, &v);
}
void Writer::attr(const std::string& object, const std::string& name, const std::string& v) {
  Handle o = open_object(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  write_string_attr(o.get(), name, v);
}
void Writer::attr(const std::string& object, const std::string& name, const std::vector<double>& v) {
  Handle o = open_object(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  if (H5Aexists(o.get(), name.c_str()) > 0) H5Adelete(o.get(), name.c_str());
  Handle a(H5Acreate2(o.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (n) H5Awrite(a.get(), H5T_NATIVE_DOUBLE, v.data());
}
void Writer::attr(const std::string& object, const std::string& name, const std::vector<std::string>& v) {
  Handle o = open_object(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  write_string_array_attr(o.get(), name, v);
}

void Writer::commit() {
  for (const auto& d : schema_->datasets) {
    if (d.optional) continue;
    bool found = std::any_of(written_.begin(), written_.end(),
                             [&](const std::string& w) { return schema::path_matches(d.path, w); });
    if (!found) throw InternalError("schema " + schema_->name + " requires dataset " + d.path + ", not written");
  }
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) throw IoError(tmp_.string(), "flush failed");
  file_.reset();
  std::error_code ec;
  fs::rename(tmp_, final_, ec);
  if (ec) throw IoError(final_.string(), "cannot rename from " + tmp_.string() + ": " + ec.message());
  committed_ = true;
}

// ---------------------------------------------------------------------------------------

Reader::Reader(const fs::path& path, const std::string& schema_name, int min_version)
    : path_(path), schema_(&schema::find(schema_name)) {
  const std::string rebuild = schema_->make_target;
  if (!fs::exists(path)) throw BadFile(path.string(), "no such file (expected a " + schema_name + " file)", rebuild);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw BadFile(path.string(), "not an HDF5 file (expected " + schema_name + ")", rebuild);
  file_ = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file_) throw BadFile(path.string(), "cannot open HDF5 file (truncated or corrupt?)", rebuild);
  if (!has_attr("/", "schema"))
    throw BadFile(path.string(), "no 'schema' attribute: not a greenwater file (expected " + schema_name + ")",
                  rebuild);
  std::string found = attr_string("/", "schema");
  if (found != schema_name)
    throw BadFile(path.string(), "schema is '" + found + "', expected '" + schema_name + "'", rebuild);
  // Checked before the conversion: a NaN or huge version would make it undefined.
  const double v = attr_f64("/", "schema_version");
  if (!(v >= 0 && v <= 1e6 && v == std::floor(v)))
    throw BadFile(path.string(), "schema_version is " + std::to_string(v) + ", expected a small non-negative integer",
                  rebuild);
  version_ = static_cast<int>(v);
  int lo = min_version < 0 ? schema_->version : min_version;
  if (version_ < lo || version_ > schema_->version)
    throw BadFile(path.string(),
                  "schema " + schema_name + " version " + std::to_string(version_) + ", this build reads version " +
                      (lo == schema_->version ? std::to_string(lo)
                                              : std::to_string(lo) + ".." + std::to_string(schema_->version)),
                  rebuild);
}

bool Reader::has(const std::string& path) const { return link_exists(file_.get(), path); }

Dims Reader::dims(const std::string& path) const {
  if (!has(path)) throw BadFile(path_.string(), "missing dataset " + path, schema_->make_target);
  Handle ds(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds) throw BadFile(path_.string(), path + " is not a dataset", schema_->make_target);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(space.get());
  Dims d(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
  return d;
}

void Reader::expect_dims(const std::string& path, const Dims& expected) const {
  Dims d = dims(path);
  if (d != expected) {
    auto str = [](const Dims& x) {
      std::string s = "[";
      for (size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + std::to_string(x[i]);
      return s + "]";
    };
    throw BadFile(path_.string(), "dataset " + path + " has dims " + str(d) + ", expected " + str(expected),
                  schema_->make_target);
  }
}

std::vector<char> Reader::read_raw(const std::string& path, hid_t mem_type, size_t elem, Dims* dims_out,
                                   int rank) const {
  Dims d = dims(path);
  if (rank >= 0 && static_cast<int>(d.size()) != rank)
    throw BadFile(path_.string(),
                  "dataset " + path + " has rank " + std::to_string(d.size()) + ", expected " + std::to_string(rank),
                  schema_->make_target);
  // The dims come from the file: a corrupt dataspace can claim more elements than any memory
  // (or than size_t counts), which must be a BadFile, not an overflow or a std::bad_alloc.
  hsize_t n = 1;
  for (auto x : d) {
    if (x != 0 && n > std::numeric_limits<hsize_t>::max() / elem / x)
      throw BadFile(path_.string(), "dataset " + path + " claims more elements than can be addressed (corrupt?)",
                    schema_->make_target);
    n *= x;
  }
  Handle ds(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
  // Nor may it claim more than its stored bytes can hold: deflate packs at most ~1030:1, and our
  // writers store every element. 64 GiB caps a corrupt storage size as well.
  const hsize_t stored = H5Dget_storage_size(ds.get());
  const hsize_t plausible = std::min<hsize_t>(hsize_t(1) << 36, stored / 8 * 8800 + (hsize_t(1) << 20));
  if (n * elem > plausible)
    throw BadFile(path_.string(),
                  "dataset " + path + " claims " + std::to_string(n) + " elements but stores " + std::to_string(stored) +
                      " bytes (corrupt?)",
                  schema_->make_target);
  std::vector<char> buf;
  try {
    buf.resize(n * elem);
  } catch (const std::bad_alloc&) {
    throw BadFile(path_.string(), "dataset " + path + " of " + std::to_string(n) + " elements does not fit in memory",
                  schema_->make_target);
  }
  Handle ftype(H5Dget_type(ds.get()), H5Tclose);
  H5T_class_t cls = H5Tget_class(ftype.get());
  H5T_class_t want = H5Tget_class(mem_type);
  if (cls != want)
    throw BadFile(path_.string(), "dataset " + path + " has the wrong element type", schema_->make_target);
  if (n > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    throw BadFile(path_.string(), "cannot read dataset " + path + " (corrupt?)", schema_->make_target);
  if (dims_out) *dims_out = d;
  return buf;
}

template <class T>
static std::vector<T> from_bytes(const std::vector<char>& b) {
  std::vector<T> v(b.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), b.data(), b.size());
  return v;
}

std::vector<double> Reader::read_f64(const std::string& p, Dims* d, int r) const {
  return from_bytes<double>(read_raw(p, H5T_NATIVE_DOUBLE, sizeof(double), d, r));
}
std::vector<float> Reader::read_f32(const std::string& p, Dims* d, int r) const {
  return from_bytes<float>(read_raw(p, H5T_NATIVE_FLOAT, sizeof(float), d, r));
}
std::vector<double> Reader::read_f32_or_f64(const std::string& p, Dims* d, int r) const {
  if (!has(p)) throw BadFile(path_.string(), "missing dataset " + p, schema_->make_target);
  {
    Handle ds(H5Dopen2(file_.get(), p.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds) throw BadFile(path_.string(), p + " is not a dataset", schema_->make_target);
    Handle ftype(H5Dget_type(ds.get()), H5Tclose);
    const size_t size = H5Tget_size(ftype.get());
    if (H5Tget_class(ftype.get()) != H5T_FLOAT || (size != 4 && size != 8))
      throw BadFile(path_.string(), "dataset " + p + " is not f32 or f64", schema_->make_target);
  }
  // H5Dread into a double memory type converts f32 on the fly.
  return from_bytes<double>(read_raw(p, H5T_NATIVE_DOUBLE, sizeof(double), d, r));
}
std::vector<int32_t> Reader::read_i32(const std::string& p, Dims* d, int r) const {
  return from_bytes<int32_t>(read_raw(p, H5T_NATIVE_INT32, sizeof(int32_t), d, r));
}
std::vector<uint8_t> Reader::read_u8(const std::string& p, Dims* d, int r) const {
  return from_bytes<uint8_t>(read_raw(p, H5T_NATIVE_UINT8, sizeof(uint8_t), d, r));
}

double Reader::read_scalar(const std::string& path) const {
  auto v = read_f64(path);
  if (v.size() != 1) throw BadFile(path_.string(), "dataset " + path + " is not a scalar", schema_->make_target);
  return v[0];
}

Eigen::MatrixXd Reader::read_matrix(const std::string& path) const {
  Dims d;
  auto v = read_f64(path, &d, 2);
  Eigen::MatrixXd m(d[0], d[1]);
  for (hsize_t i = 0; i < d[0]; ++i)
    for (hsize_t j = 0; j < d[1]; ++j) m(i, j) = v[i * d[1] + j];
  return m;
}

std::vector<std::string> Reader::read_strings(const std::string& path) const {
  if (!has(path)) throw BadFile(path_.string(), "missing dataset " + path, schema_->make_target);
  Handle ds(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds) throw BadFile(path_.string(), path + " is not a dataset", schema_->make_target);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw BadFile(path_.string(), "cannot read the dataspace of " + path, schema_->make_target);
  Handle ftype(H5Dget_type(ds.get()), H5Tclose);
  if (H5Tget_class(ftype.get()) != H5T_STRING || H5Tis_variable_str(ftype.get()) <= 0)
    throw BadFile(path_.string(), "dataset " + path + " is not a variable-length string dataset", schema_->make_target);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  // The memory type must carry the file's character set: HDF5 does not convert ASCII <-> UTF-8.
  H5Tset_cset(type.get(), H5Tget_cset(ftype.get()));
  std::vector<char*> ptrs(static_cast<size_t>(n), nullptr);
  if (n > 0 && H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    throw BadFile(path_.string(), "cannot read string dataset " + path, schema_->make_target);
  std::vector<std::string> out;
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  if (n > 0) H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, ptrs.data());
  return out;
}

std::string Reader::read_string(const std::string& path) const {
  auto v = read_strings(path);
  if (v.size() != 1) throw BadFile(path_.string(), "dataset " + path + " is not a single string", schema_->make_target);
  return v[0];
}

bool Reader::has_attr(const std::string& object, const std::string& name) const {
  Handle o = open_object(file_.get(), object);
  return o && H5Aexists(o.get(), name.c_str()) > 0;
}

double Reader::attr_f64(const std::string& object, const std::string& name) const {
  Handle o = open_object(file_.get(), object);
  if (!o || H5Aexists(o.get(), name.c_str()) <= 0)
    throw BadFile(path_.string(), "missing attribute " + object + "@" + name, schema_->make_target);
  Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not a scalar", schema_->make_target);
  double v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not numeric", schema_->make_target);
  return v;
}

std::string Reader::attr_string(const std::string& object, const std::string& name) const {
  Handle o = open_object(file_.get(), object);
  if (!o || H5Aexists(o.get(), name.c_str()) <= 0)
    throw BadFile(path_.string(), "missing attribute " + object + "@" + name, schema_->make_target);
  Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle ftype(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(ftype.get()) != H5T_STRING)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not a string", schema_->make_target);
  // One string is read below: an array would be written past the buffer.
  Handle space(H5Aget_space(a.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not a single string",
                  schema_->make_target);
  if (H5Tis_variable_str(ftype.get()) > 0) {
    char* p = nullptr;
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.get(), H5T_VARIABLE);
    H5Tset_cset(mt.get(), H5Tget_cset(ftype.get()));
    H5Aread(a.get(), mt.get(), &p);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  size_t n = H5Tget_size(ftype.get());
  std::string s(n, '\0');
  H5Aread(a.get(), ftype.get(), s.data());
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  return s;
}

std::vector<std::string> Reader::list(const std::string& group) const {
  std::vector<std::string> names;
  if (!has(group)) return names;
  Handle g(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g) return names;
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0)
    throw BadFile(path_.string(), "cannot read group " + group + " (corrupt?)", schema_->make_target);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    ssize_t len = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0)
      throw BadFile(path_.string(), "cannot read the member names of group " + group + " (corrupt?)",
                    schema_->make_target);
    std::string s(static_cast<size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, s.data(), s.size(), H5P_DEFAULT);
    s.resize(static_cast<size_t>(len));
    names.push_back(s);
  }
  return names;
}

}  // namespace gw::h5
