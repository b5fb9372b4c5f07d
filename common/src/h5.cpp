#include "gw/h5.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <system_error>

#include <spdlog/spdlog.h>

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

// Chunks of about this size: small enough that reading one value does not inflate much,
// large enough that the chunk index and the 4-byte checksums are negligible.
constexpr hsize_t chunk_bytes = 256 * 1024;

// Attributes and group members stay in the object header (checksummed) up to this many per
// object. Past the default 8, HDF5 moves them to a fractal heap and B-tree ("dense" storage):
// heap objects over 4 KiB ("huge") have no checksum there, and HDF5 1.10 frees garbage while
// cleaning up after a checksum failure in a dense group's name index (a crash, not an error).
constexpr unsigned max_compact = 1000;

void keep_attributes_compact(hid_t ocpl) { H5Pset_attr_phase_change(ocpl, max_compact, max_compact); }
void keep_links_compact(hid_t gcpl) { H5Pset_link_phase_change(gcpl, max_compact, max_compact); }

// The innermost reason on HDF5's error stack, e.g. "data error detected by Fletcher32
// checksum" or "incorrect metadata checksum after all read attempts"; "" if none.
std::string hdf5_reason(bool* checksum) {
  std::vector<std::string> descs;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* e, void* d) -> herr_t {
        if (e->desc && *e->desc) static_cast<std::vector<std::string>*>(d)->push_back(e->desc);
        return 0;
      },
      &descs);
  *checksum = false;
  for (const auto& s : descs)
    if (s.find("checksum") != std::string::npos) {
      *checksum = true;
      return s;
    }
  return descs.empty() ? std::string() : descs.front();
}

Handle utf8_string_type(size_t size) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<size_t>(1, size));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// n fixed-length strings of the longest one's size, NUL-padded, back to back.
std::vector<char> pack_strings(const std::vector<std::string>& v, size_t* size) {
  *size = 1;
  for (const auto& s : v) *size = std::max(*size, s.size());
  std::vector<char> buf(v.size() * *size, '\0');
  for (size_t i = 0; i < v.size(); ++i) std::memcpy(buf.data() + i * *size, v[i].data(), v[i].size());
  return buf;
}

std::vector<std::string> unpack_strings(const std::vector<char>& buf, size_t size) {
  std::vector<std::string> out;
  for (size_t off = 0; off + size <= buf.size(); off += size) {
    const char* p = buf.data() + off;
    out.emplace_back(p, std::find(p, p + size, '\0'));
  }
  return out;
}

void check_attribute_size(const std::string& name, size_t bytes) {
  if (bytes > Writer::max_attribute_bytes)
    throw InternalError("attribute " + name + " has " + std::to_string(bytes) + " bytes, more than the " +
                        std::to_string(Writer::max_attribute_bytes) +
                        " an object header holds with its checksum; store it as a dataset");
}

void write_attr(hid_t obj, const std::string& name, hid_t type, hid_t space, const void* data) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a) throw InternalError("cannot create attribute " + name);
  if (data && H5Awrite(a.get(), type, data) < 0) throw InternalError("cannot write attribute " + name);
}

void write_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  check_attribute_size(name, value.size());
  Handle type = utf8_string_type(value.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  std::string v = value.empty() ? std::string(1, '\0') : value;
  write_attr(obj, name, type.get(), space.get(), v.data());
}

void write_string_array_attr(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  size_t size = 0;
  const std::vector<char> buf = pack_strings(values, &size);
  check_attribute_size(name, buf.size());
  Handle type = utf8_string_type(size);
  hsize_t n = values.size();
  Handle space(n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL), H5Sclose);
  write_attr(obj, name, type.get(), space.get(), n ? buf.data() : nullptr);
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

Handle open_any(hid_t file, const std::string& path) {
  if (path == "/") return Handle(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
  if (!link_exists(file, path)) return {};
  return Handle(H5Oopen(file, path.c_str(), H5P_DEFAULT), H5Oclose);
}

// Layout of a dataset of these dims and element size: see the class comment in gw/h5.h.
Handle dataset_creation(const Dims& dims, size_t elem, bool compress) {
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  keep_attributes_compact(dcpl.get());
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  if (dims.empty() || total == 0) {
    // HDF5 chunks only non-empty simple dataspaces; compact data lives in the object header.
    H5Pset_layout(dcpl.get(), H5D_COMPACT);
    return dcpl;
  }
  // Chunk: whole trailing dims, leading dim cut so a chunk is about chunk_bytes.
  Dims chunk = dims;
  const hsize_t inner = total / dims[0];
  const hsize_t lead = std::max<hsize_t>(1, chunk_bytes / std::max<hsize_t>(1, inner * elem));
  chunk[0] = std::min(dims[0], lead);
  H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 1);
  }
  // Last on write, so first on read: a corrupt chunk is caught before it is inflated.
  H5Pset_fletcher32(dcpl.get());
  return dcpl;
}

}  // namespace

Writer::Writer(const fs::path& final_path, const std::string& schema_name, const Provenance& prov)
    : final_(final_path), tmp_(final_path.string() + ".tmp"), schema_(&schema::find(schema_name)) {
  if (final_.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(final_.parent_path(), ec);
  }
  // The 1.10 format: checksums on every metadata structure (superblock v3, object header
  // v2, fixed/extensible-array chunk indexes); 1.8 would index chunks by unchecksummed B-trees.
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  keep_attributes_compact(fcpl.get());
  keep_links_compact(fcpl.get());  // the root group's
  file_ = Handle(H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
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
      Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
      keep_attributes_compact(gcpl.get());
      keep_links_compact(gcpl.get());
      Handle h(H5Gcreate2(file_.get(), g.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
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
  Handle dcpl = dataset_creation(dims, H5Tget_size(mem_type), compress);
  hsize_t total = 1;
  for (auto d : dims) total *= d;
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
  size_t size = 0;
  const std::vector<char> buf = pack_strings(v, &size);
  Handle type = utf8_string_type(size);
  hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle dcpl = dataset_creation({n}, size, false);
  Handle ds(H5Dcreate2(file_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds) throw IoError(tmp_.string(), "cannot create dataset " + path);
  if (n && H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    throw IoError(tmp_.string(), "cannot write dataset " + path);
  describe(ds.get(), *spec);
  written_.push_back(path);
}

void Writer::write_string(const std::string& path, const std::string& v) {
  const schema::Dataset* spec = schema::match(*schema_, path);
  if (!spec || spec->type != "str") throw InternalError("string dataset " + path + " not in schema " + schema_->name);
  check_attribute_size(path, v.size());  // compact, like an attribute
  ensure_groups(path);
  Handle type = utf8_string_type(v.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle dcpl = dataset_creation({}, v.size(), false);
  Handle ds(H5Dcreate2(file_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds) throw IoError(tmp_.string(), "cannot create dataset " + path);
  std::string s = v.empty() ? std::string(1, '\0') : v;
  if (H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
    throw IoError(tmp_.string(), "cannot write dataset " + path);
  describe(ds.get(), *spec);
  written_.push_back(path);
}

void Writer::attr(const std::string& object, const std::string& name, double v) {
  Handle o = open_any(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr(o.get(), name, H5T_NATIVE_DOUBLE, space.get(), &v);
}
void Writer::attr(const std::string& object, const std::string& name, int64_t v) {
  Handle o = open_any(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr(o.get(), name, H5T_NATIVE_INT64, space.get(), &v);
}
void Writer::attr(const std::string& object, const std::string& name, const std::string& v) {
  Handle o = open_any(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  write_string_attr(o.get(), name, v);
}
void Writer::attr(const std::string& object, const std::string& name, const std::vector<double>& v) {
  Handle o = open_any(file_.get(), object);
  if (!o) throw InternalError("attribute on missing object " + object);
  check_attribute_size(name, v.size() * sizeof(double));
  hsize_t n = v.size();
  Handle space(n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL), H5Sclose);
  write_attr(o.get(), name, H5T_NATIVE_DOUBLE, space.get(), n ? v.data() : nullptr);
}
void Writer::attr(const std::string& object, const std::string& name, const std::vector<std::string>& v) {
  Handle o = open_any(file_.get(), object);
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

void Reader::fail(const std::string& what) const {
  bool checksum = false;
  const std::string reason = hdf5_reason(&checksum);
  std::string msg = what;
  if (checksum)
    msg += ": checksum mismatch, the file is corrupt (HDF5: " + reason + ")";
  else if (!reason.empty())
    msg += " (HDF5: " + reason + ")";
  throw BadFile(path_.string(), msg, schema_->make_target);
}

Reader::Reader(const fs::path& path, const std::string& schema_name, int min_version)
    : path_(path), schema_(&schema::find(schema_name)) {
  const std::string rebuild = schema_->make_target;
  if (!fs::exists(path)) throw BadFile(path.string(), "no such file (expected a " + schema_name + " file)", rebuild);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw BadFile(path.string(), "not an HDF5 file (expected " + schema_name + ")", rebuild);
  file_ = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file_) fail("cannot open HDF5 file (truncated or corrupt?)");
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
  // Superblock version 3 is the 1.10 format the Writer uses (checksums throughout).
  H5F_info2_t info;
  checksummed_ = H5Fget_info2(file_.get(), &info) >= 0 && info.super.version >= 3;
  if (!checksummed_)
    spdlog::warn("{}: written without checksums (by an earlier greenwater or another tool): corruption in it "
                 "cannot be detected; rebuild it with `{}`",
                 path.string(), rebuild);
}

bool Reader::has(const std::string& path) const {
  if (path == "/") return true;
  // Every prefix: H5Lexists fails on a missing intermediate group. A failure that is not
  // absence (a corrupt group) must not read as "absent", which would skip optional data.
  size_t pos = 0;
  for (;;) {
    pos = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, pos);
    const htri_t e = H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT);
    if (e < 0) fail("cannot look up " + prefix);
    if (e == 0) return false;
    if (pos == std::string::npos) return true;
  }
}

Handle Reader::open_object(const std::string& path) const {
  if (path == "/") {
    Handle g(H5Gopen2(file_.get(), "/", H5P_DEFAULT), H5Gclose);
    if (!g) fail("cannot open the root group");
    return g;
  }
  if (!has(path)) return {};
  Handle o(H5Oopen(file_.get(), path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!o) fail("cannot open " + path);
  return o;
}

Handle Reader::open_dataset(const std::string& path) const {
  if (!has(path)) throw BadFile(path_.string(), "missing dataset " + path, schema_->make_target);
  Handle o(H5Oopen(file_.get(), path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!o) fail("cannot open dataset " + path);
  if (H5Iget_type(o.get()) != H5I_DATASET)
    throw BadFile(path_.string(), path + " is not a dataset", schema_->make_target);
  return o;  // a dataset id, closed by H5Oclose like any object
}

Handle Reader::open_attr(const std::string& object, const std::string& name) const {
  Handle o = open_object(object);
  const htri_t e = o ? H5Aexists(o.get(), name.c_str()) : 0;
  if (e < 0) fail("cannot look up attribute " + object + "@" + name);
  if (e == 0) throw BadFile(path_.string(), "missing attribute " + object + "@" + name, schema_->make_target);
  Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a) fail("cannot open attribute " + object + "@" + name);
  return a;
}

Dims Reader::dims(const std::string& path) const {
  Handle ds = open_dataset(path);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const int rank = space ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0) fail("cannot read the dataspace of " + path);
  Dims d(static_cast<size_t>(rank));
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
  Handle ds = open_dataset(path);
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
  if (!ftype) fail("cannot read the element type of " + path);
  H5T_class_t cls = H5Tget_class(ftype.get());
  H5T_class_t want = H5Tget_class(mem_type);
  if (cls != want)
    throw BadFile(path_.string(), "dataset " + path + " has the wrong element type", schema_->make_target);
  if (n > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    fail("cannot read dataset " + path);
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
  {
    Handle ds = open_dataset(p);
    Handle ftype(H5Dget_type(ds.get()), H5Tclose);
    if (!ftype) fail("cannot read the element type of " + p);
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
std::vector<int64_t> Reader::read_i64(const std::string& p, Dims* d, int r) const {
  return from_bytes<int64_t>(read_raw(p, H5T_NATIVE_INT64, sizeof(int64_t), d, r));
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
  Handle ds = open_dataset(path);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const hssize_t n = space ? H5Sget_simple_extent_npoints(space.get()) : -1;
  Handle ftype(H5Dget_type(ds.get()), H5Tclose);
  if (n < 0 || !ftype) fail("cannot read the dataspace or type of " + path);
  if (H5Tget_class(ftype.get()) != H5T_STRING)
    throw BadFile(path_.string(), "dataset " + path + " is not a string dataset", schema_->make_target);
  std::vector<std::string> out;
  if (H5Tis_variable_str(ftype.get()) > 0) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    // The memory type must carry the file's character set: HDF5 does not convert ASCII <-> UTF-8.
    H5Tset_cset(type.get(), H5Tget_cset(ftype.get()));
    std::vector<char*> ptrs(static_cast<size_t>(n), nullptr);
    if (n > 0 && H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
      fail("cannot read string dataset " + path);
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    if (n > 0) H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, ptrs.data());
    return out;
  }
  const size_t size = H5Tget_size(ftype.get());
  std::vector<char> buf(static_cast<size_t>(n) * size);
  if (n > 0 && H5Dread(ds.get(), ftype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    fail("cannot read string dataset " + path);
  return unpack_strings(buf, size);
}

std::string Reader::read_string(const std::string& path) const {
  auto v = read_strings(path);
  if (v.size() != 1) throw BadFile(path_.string(), "dataset " + path + " is not a single string", schema_->make_target);
  return v[0];
}

bool Reader::has_attr(const std::string& object, const std::string& name) const {
  Handle o = open_object(object);
  if (!o) return false;
  const htri_t e = H5Aexists(o.get(), name.c_str());
  if (e < 0) fail("cannot look up attribute " + object + "@" + name);
  return e > 0;
}

bool Reader::attr_is_string(const std::string& object, const std::string& name) const {
  Handle a = open_attr(object, name);
  Handle ftype(H5Aget_type(a.get()), H5Tclose);
  if (!ftype) fail("cannot read the type of attribute " + object + "@" + name);
  return H5Tget_class(ftype.get()) == H5T_STRING;
}

std::vector<std::string> Reader::attr_names(const std::string& object) const {
  Handle o = open_object(object);
  if (!o) throw BadFile(path_.string(), "missing object " + object, schema_->make_target);
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(
          o.get(), H5_INDEX_NAME, H5_ITER_INC, &idx,
          [](hid_t, const char* name, const H5A_info_t*, void* d) -> herr_t {
            static_cast<std::vector<std::string>*>(d)->push_back(name);
            return 0;
          },
          &names) < 0)
    fail("cannot list the attributes of " + object);
  return names;
}

std::vector<double> Reader::attr_f64s(const std::string& object, const std::string& name) const {
  Handle a = open_attr(object, name);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  Handle ftype(H5Aget_type(a.get()), H5Tclose);
  const hssize_t n = space ? H5Sget_simple_extent_npoints(space.get()) : -1;
  if (n < 0 || !ftype) fail("cannot read attribute " + object + "@" + name);
  const H5T_class_t cls = H5Tget_class(ftype.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not numeric", schema_->make_target);
  std::vector<double> v(static_cast<size_t>(n));
  if (n > 0 && H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data()) < 0) fail("cannot read attribute " + object + "@" + name);
  return v;
}

double Reader::attr_f64(const std::string& object, const std::string& name) const {
  Handle a = open_attr(object, name);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not a scalar", schema_->make_target);
  double v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not numeric", schema_->make_target);
  return v;
}

std::vector<std::string> Reader::attr_strings(const std::string& object, const std::string& name) const {
  Handle a = open_attr(object, name);
  Handle ftype(H5Aget_type(a.get()), H5Tclose);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  const hssize_t n = space ? H5Sget_simple_extent_npoints(space.get()) : -1;
  if (n < 0 || !ftype) fail("cannot read attribute " + object + "@" + name);
  if (H5Tget_class(ftype.get()) != H5T_STRING)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not a string", schema_->make_target);
  if (H5Tis_variable_str(ftype.get()) > 0) {
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.get(), H5T_VARIABLE);
    H5Tset_cset(mt.get(), H5Tget_cset(ftype.get()));
    std::vector<char*> ptrs(static_cast<size_t>(n), nullptr);
    if (n > 0 && H5Aread(a.get(), mt.get(), ptrs.data()) < 0) fail("cannot read attribute " + object + "@" + name);
    std::vector<std::string> out;
    for (char* p : ptrs) {
      out.emplace_back(p ? p : "");
      H5free_memory(p);
    }
    return out;
  }
  const size_t size = H5Tget_size(ftype.get());
  std::vector<char> buf(static_cast<size_t>(n) * size);
  if (n > 0 && H5Aread(a.get(), ftype.get(), buf.data()) < 0) fail("cannot read attribute " + object + "@" + name);
  return unpack_strings(buf, size);
}

std::string Reader::attr_string(const std::string& object, const std::string& name) const {
  auto v = attr_strings(object, name);
  if (v.size() != 1)
    throw BadFile(path_.string(), "attribute " + object + "@" + name + " is not a single string", schema_->make_target);
  return v[0];
}

std::vector<std::string> Reader::list(const std::string& group) const {
  std::vector<std::string> names;
  if (!has(group)) return names;
  Handle g(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g) fail("cannot open group " + group);
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0) fail("cannot read group " + group);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    ssize_t len = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail("cannot list group " + group);
    std::string s(static_cast<size_t>(len) + 1, '\0');
    if (H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, s.data(), s.size(), H5P_DEFAULT) < 0)
      fail("cannot list group " + group);
    s.resize(static_cast<size_t>(len));
    names.push_back(s);
  }
  return names;
}

}  // namespace gw::h5
