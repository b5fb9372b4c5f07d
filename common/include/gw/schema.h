// The registry of every HDF5 file greenwater writes. docs/file-formats.md is generated
// from it (`gw-schema-doc`), and a test fails when the two differ.
//
// Conventions for all files: SI units; arrays row-major (C order, HDF5's native order;
// the last index varies fastest); frames named per dataset, see docs/conventions.md.
// Each file carries root attributes `schema` (name) and `schema_version` (integer) and
// the provenance attributes listed in provenance_attributes().
#pragma once
#include <string>
#include <vector>

namespace gw::schema {

struct Dataset {
  std::string path;         // may contain one-component wildcards: /surfaces/{group}/pressure
  std::string type;         // f64, f32, i32, i64, u8, str
  std::string dims;         // e.g. "[n_time, 6]" or "scalar"
  std::string units;        // SI, "1" for dimensionless, "-" for none
  std::string frame;        // body / seakeeping / earth / deck / none
  std::string description;
  bool optional = false;
};

struct Attribute {
  std::string object;  // "/" or a dataset/group path
  std::string name;
  std::string type;
  std::string units;
  std::string description;
};

struct FileSchema {
  std::string name;         // e.g. "greenwater.hydro"
  int version = 1;
  std::string producer;     // e.g. "motion hydro"
  std::string make_target;  // what rebuilds it, e.g. "make -f Makefile.pipeline hydro"
  std::string description;
  std::vector<Dataset> datasets;
  std::vector<Attribute> attributes;
  std::vector<std::string> notes;  // conventions specific to this file
};

const std::vector<FileSchema>& all();
// Throws gw::InternalError if the name is not registered.
const FileSchema& find(const std::string& name);
// The dataset spec whose path pattern matches `path`, or nullptr.
const Dataset* match(const FileSchema& s, const std::string& path);
bool path_matches(const std::string& pattern, const std::string& path);

std::vector<Attribute> provenance_attributes();

// Markdown for docs/file-formats.md.
std::string render_markdown();

// Shared contract: the surface groups on which deck-flow loads are reported.
// Names are fixed; which groups a ship has depends on its data.
const std::vector<std::string>& surface_group_names();

}  // namespace gw::schema
