// HDF5 handoff files. Writers write "<name>.tmp" and rename on commit() (no partial
// output on failure); every dataset written must be in the schema registry and gets
// its units/dims/frame/description attributes from there. Readers open read-only and
// check the schema name and version.
//
// Corruption at rest (docs/file-formats.md, "Checksums"): files are written in the HDF5
// 1.10 format, whose superblock, object headers (holding every attribute and the compact
// scalars), B-trees, heaps and chunk indexes each carry a checksum, and every non-empty
// array dataset is chunked with the Fletcher32 filter; no variable-length data (whose
// global heap has no checksum) is written. HDF5 verifies all of it on read, and the Reader
// turns a mismatch into BadFile naming the file, the dataset or attribute and the make target.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gw/schema.h"
#include "gw/stage.h"

namespace gw::h5 {

using Dims = std::vector<hsize_t>;

// RAII for an hid_t with its matching close function.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), close_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  void reset();
  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

class Writer {
 public:
  // Opens final_path + ".tmp" for writing; writes schema name/version and provenance.
  Writer(const std::filesystem::path& final_path, const std::string& schema_name, const Provenance& prov);
  ~Writer();  // not committed: closes and removes the .tmp
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Row-major data of the given dims, chunked with a Fletcher32 checksum per chunk (scalars
  // and empty datasets: compact, inside the checksummed object header). compress: shuffle +
  // deflate level 1 as well: on the study's deck files level 4 packs only 3-7 % tighter and
  // deflates about 40 % slower (h5repack of a CG47 SS7 deckflow.h5: 5.2 vs 7.2 s).
  void write(const std::string& path, const double* data, const Dims& dims, bool compress = false);
  void write(const std::string& path, const float* data, const Dims& dims, bool compress = false);
  void write(const std::string& path, const int32_t* data, const Dims& dims, bool compress = false);
  void write(const std::string& path, const int64_t* data, const Dims& dims, bool compress = false);
  void write(const std::string& path, const uint8_t* data, const Dims& dims, bool compress = false);
  void write(const std::string& path, const std::vector<double>& v) { write(path, v.data(), {v.size()}); }
  void write(const std::string& path, const std::vector<int32_t>& v) { write(path, v.data(), {v.size()}); }
  // Strings are stored fixed-length (the longest, NUL-padded), UTF-8.
  void write(const std::string& path, const std::vector<std::string>& v);
  void write_scalar(const std::string& path, double v);
  void write_string(const std::string& path, const std::string& v);
  // Any Eigen matrix, stored row-major whatever its own storage order.
  template <class Derived>
  void write_matrix(const std::string& path, const Eigen::DenseBase<Derived>& m) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m.template cast<double>();
    write(path, r.data(), {static_cast<hsize_t>(r.rows()), static_cast<hsize_t>(r.cols())});
  }

  // Attributes on the root ("/") or on a written dataset/group. Kept in the object header
  // (checksummed), so each is limited to max_attribute_bytes (InternalError beyond).
  void attr(const std::string& object, const std::string& name, double v);
  void attr(const std::string& object, const std::string& name, int64_t v);
  void attr(const std::string& object, const std::string& name, const std::string& v);
  void attr(const std::string& object, const std::string& name, const std::vector<double>& v);
  void attr(const std::string& object, const std::string& name, const std::vector<std::string>& v);
  static constexpr size_t max_attribute_bytes = 60000;

  hid_t file() const { return file_.get(); }
  const schema::FileSchema& file_schema() const { return *schema_; }
  // Flushes, closes and renames .tmp to the final name. Checks every non-optional
  // dataset of the schema was written (else InternalError).
  void commit();

 private:
  void write_raw(const std::string& path, hid_t mem_type, const void* data, const Dims& dims, bool compress,
                 const char* type_name);
  void ensure_groups(const std::string& path);
  void describe(hid_t obj, const schema::Dataset& spec);
  std::filesystem::path final_, tmp_;
  const schema::FileSchema* schema_;
  Handle file_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

class Reader {
 public:
  // Throws BadFile naming the file: not HDF5, wrong schema, or a version outside
  // [min_version, schema's current version]; the message names the make target.
  // Every read below throws BadFile naming the file and the dataset or attribute when HDF5
  // cannot read it, a checksum mismatch included.
  Reader(const std::filesystem::path& path, const std::string& schema_name, int min_version = -1);
  const std::filesystem::path& path() const { return path_; }
  int version() const { return version_; }
  // False for files written before greenwater stored checksums (a warning is logged on open):
  // corruption in them cannot be detected.
  bool checksummed() const { return checksummed_; }
  bool has(const std::string& path) const;
  Dims dims(const std::string& path) const;
  // Reads a whole dataset; expected_rank >= 0 is checked; BadFile on mismatch.
  std::vector<double> read_f64(const std::string& path, Dims* dims = nullptr, int expected_rank = -1) const;
  std::vector<float> read_f32(const std::string& path, Dims* dims = nullptr, int expected_rank = -1) const;
  // A floating-point dataset stored in single (f32) or double (f64) precision, returned as
  // double (f32 -> f64 is exact); BadFile for any other element type. For series a schema
  // version moved from f64 to f32, so one reader serves the old and the new files.
  std::vector<double> read_f32_or_f64(const std::string& path, Dims* dims = nullptr, int expected_rank = -1) const;
  std::vector<int32_t> read_i32(const std::string& path, Dims* dims = nullptr, int expected_rank = -1) const;
  std::vector<int64_t> read_i64(const std::string& path, Dims* dims = nullptr, int expected_rank = -1) const;
  std::vector<uint8_t> read_u8(const std::string& path, Dims* dims = nullptr, int expected_rank = -1) const;
  // Fixed-length (this version) or variable-length (earlier files) strings.
  std::vector<std::string> read_strings(const std::string& path) const;
  double read_scalar(const std::string& path) const;
  std::string read_string(const std::string& path) const;
  Eigen::MatrixXd read_matrix(const std::string& path) const;  // rank-2 dataset
  // Checks that a dataset has exactly these dims (BadFile otherwise).
  void expect_dims(const std::string& path, const Dims& expected) const;
  double attr_f64(const std::string& object, const std::string& name) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  // Every element of a numeric or string attribute (scalar or array).
  std::vector<double> attr_f64s(const std::string& object, const std::string& name) const;
  std::vector<std::string> attr_strings(const std::string& object, const std::string& name) const;
  bool has_attr(const std::string& object, const std::string& name) const;
  bool attr_is_string(const std::string& object, const std::string& name) const;
  std::vector<std::string> attr_names(const std::string& object) const;
  std::vector<std::string> list(const std::string& group) const;  // member names
  hid_t file() const { return file_.get(); }

 private:
  std::vector<char> read_raw(const std::string& path, hid_t mem_type, size_t elem, Dims* dims, int rank) const;
  Handle open_dataset(const std::string& path) const;
  Handle open_object(const std::string& path) const;
  Handle open_attr(const std::string& object, const std::string& name) const;
  // BadFile: `what` and, when HDF5 reports one, its reason (a checksum mismatch said so).
  [[noreturn]] void fail(const std::string& what) const;
  std::filesystem::path path_;
  const schema::FileSchema* schema_;
  Handle file_;
  int version_ = 0;
  bool checksummed_ = false;
};

}  // namespace gw::h5
