#include "gw/schema.h"

#include <sstream>

#include "gw/errors.h"
#include "schemas/schemas.h"

namespace gw::schema {

const std::vector<FileSchema>& all() {
  static const std::vector<FileSchema> registry = {motion_schema(), hydro_schema(),    rao_schema(),
                                                   deckflow_schema(), loads_schema(), structcheck_schema(),
                                                   relmotion_schema(), decay_schema()};
  return registry;
}

const FileSchema& find(const std::string& name) {
  for (const auto& s : all())
    if (s.name == name) return s;
  throw InternalError("schema '" + name + "' is not registered");
}

bool path_matches(const std::string& pattern, const std::string& path) {
  size_t i = 0, j = 0;
  while (i < pattern.size() && j < path.size()) {
    if (pattern[i] == '{') {
      size_t close = pattern.find('}', i);
      if (close == std::string::npos) return false;
      size_t end = path.find('/', j);
      if (end == std::string::npos) end = path.size();
      if (end == j) return false;
      i = close + 1;
      j = end;
    } else {
      if (pattern[i] != path[j]) return false;
      ++i;
      ++j;
    }
  }
  return i == pattern.size() && j == path.size();
}

const Dataset* match(const FileSchema& s, const std::string& path) {
  for (const auto& d : s.datasets)
    if (path_matches(d.path, path)) return &d;
  return nullptr;
}

std::vector<Attribute> provenance_attributes() {
  return {
      {"/", "schema", "str", "-", "schema name, e.g. greenwater.hydro"},
      {"/", "schema_version", "i64", "-", "integer schema version; readers reject others"},
      {"/", "tool", "str", "-", "executable and sub-command that wrote the file"},
      {"/", "tool_version", "str", "-", "`git describe --dirty` of the build"},
      {"/", "command_line", "str", "-", "the full command line, shell-quoted"},
      {"/", "created_utc", "str", "-", "ISO 8601 UTC time of writing"},
      {"/", "host", "str", "-", "host name"},
      {"/", "input_paths", "str[]", "-", "every input file read"},
      {"/", "input_sha256", "str[]", "-", "sha256 of each input, same order"},
      {"/", "resolved_inputs", "str", "-", "TOML echo of every input value used, defaults included"},
      {"/", "conventions", "str", "-", "units, storage order and frames statement"},
  };
}

const std::vector<std::string>& surface_group_names() {
  static const std::vector<std::string> names = {"deck",     "bulwark_port",    "bulwark_stbd",    "bulkhead",
                                                 "bulkhead_aft", "house_side_port", "house_side_stbd"};
  return names;
}

std::string render_markdown() {
  std::ostringstream o;
  o << "# File formats\n\n"
    << "<!-- Generated from common/src/schemas/*.cpp by `build/bin/gw-schema-doc`; do not edit by hand.\n"
    << "     The test `schema.docs_up_to_date` fails when this file and the registry differ. -->\n\n"
    << "Every HDF5 file greenwater writes is listed here. All values are SI; arrays are stored row-major\n"
    << "(C order: the last index varies fastest), which h5py and HDFView show as written. Frames are defined\n"
    << "in [conventions.md](conventions.md). Each dataset carries the attributes `units`, `dims`, `frame` and\n"
    << "`description` from this registry. A reader that finds another schema or version stops with exit\n"
    << "code 4 and names the make target that rebuilds the file.\n\n"
    << "## Storage and checksums\n\n"
    << "Files are written in the HDF5 1.10 format (superblock version 3), in which the superblock, every\n"
    << "object header (holding the attributes, the group members and the scalar datasets, stored compact)\n"
    << "and every chunk index carry a checksum. Every dataset with at least one element and one dimension is\n"
    << "chunked with the Fletcher32 checksum filter (after shuffle and deflate level 1 where compressed; `h5dump -p`\n"
    << "shows `CHECKSUM FLETCHER32`). Strings, in datasets and attributes, are fixed-length (NUL-padded,\n"
    << "UTF-8): variable-length data would live in HDF5's global heap, which has no checksum. HDF5 checks all\n"
    << "of it on every read; greenwater's readers (`gw::h5::Reader`) stop with exit code 4 naming the file,\n"
    << "the dataset or attribute, the checksum mismatch and the make target. h5py reads the files as usual\n"
    << "(fixed-length strings come back as `bytes`). Files written before checksums were stored (superblock\n"
    << "version 0, variable-length strings) are still read, with a warning that corruption in them would go\n"
    << "unnoticed; the study DAG rewrites them anyway, since every product depends on the tool that makes it.\n\n"
    << "## Attributes on the root group of every file\n\n| attribute | type | meaning |\n|---|---|---|\n";
  for (const auto& a : provenance_attributes()) o << "| `" << a.name << "` | " << a.type << " | " << a.description << " |\n";
  o << "\n";
  for (const auto& s : all()) {
    o << "## `" << s.name << "` version " << s.version << "\n\n"
      << s.description << "\n\n"
      << "- written by: `" << s.producer << "`\n"
      << "- rebuilt by: `" << s.make_target << "`\n\n";
    if (!s.datasets.empty()) {
      o << "| dataset | type | dims | units | frame | description |\n|---|---|---|---|---|---|\n";
      for (const auto& d : s.datasets)
        o << "| `" << d.path << "`" << (d.optional ? " (optional)" : "") << " | " << d.type << " | " << d.dims
          << " | " << d.units << " | " << d.frame << " | " << d.description << " |\n";
      o << "\n";
    }
    if (!s.attributes.empty()) {
      o << "| attribute | on | type | units | description |\n|---|---|---|---|---|\n";
      for (const auto& a : s.attributes)
        o << "| `" << a.name << "` | `" << a.object << "` | " << a.type << " | " << a.units << " | "
          << a.description << " |\n";
      o << "\n";
    }
    for (const auto& n : s.notes) o << "- " << n << "\n";
    if (!s.notes.empty()) o << "\n";
  }
  return o.str();
}

}  // namespace gw::schema
