// Case files in TOML. Keys carry their unit in their name (draft_m, speed_kn, heading_deg).
// Every value read is range-checked, with the unit in the error; after reading, call
// CaseFile::check_unknown() so that any key nobody asked for is an error with its line.
// Every value read (defaults included) is recorded for the echo into logs and outputs.
#pragma once
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace gw::cfg {

inline constexpr double inf = std::numeric_limits<double>::infinity();

struct Context;  // shared by all Tables of one file

class Table {
 public:
  Table(const toml::table* t, std::shared_ptr<Context> ctx, std::string prefix);

  bool has(const std::string& key) const;
  // Numbers: required / with default; [lo, hi] inclusive; unit for the message ("m", "kn", "deg", "1").
  double number(const std::string& key, double lo, double hi, const std::string& unit) const;
  double number_or(const std::string& key, double def, double lo, double hi, const std::string& unit) const;
  int64_t integer(const std::string& key, int64_t lo, int64_t hi) const;
  int64_t integer_or(const std::string& key, int64_t def, int64_t lo, int64_t hi) const;
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool def) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& def) const;
  // One of `choices`; the error lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::optional<std::string>& def = std::nullopt) const;
  std::vector<double> numbers(const std::string& key, double lo, double hi, const std::string& unit,
                              size_t min_count = 1, size_t max_count = SIZE_MAX) const;
  std::vector<double> numbers_or(const std::string& key, const std::vector<double>& def, double lo, double hi,
                                 const std::string& unit) const;
  std::vector<std::string> strings(const std::string& key) const;
  // Sub-table / array of tables. table() throws if absent.
  Table table(const std::string& key) const;
  std::optional<Table> table_opt(const std::string& key) const;
  std::vector<Table> tables(const std::string& key) const;  // absent -> empty

  std::string field(const std::string& key) const;  // "deck.camber_m" for messages
  const std::string& file() const;
  // Throws BadInput for this file/field with the given expectation.
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

 private:
  const toml::node* get(const std::string& key) const;  // marks known + consumed
  void record(const std::string& key, const std::string& value, bool is_default) const;
  const toml::table* t_;
  std::shared_ptr<Context> ctx_;
  std::string prefix_;
};

class CaseFile {
 public:
  // Parse errors -> BadInput naming file:line:column.
  static CaseFile load(const std::filesystem::path& path);
  static CaseFile parse(const std::string& text, const std::string& name);  // for tests
  Table root() const;
  // Every key nobody read is an error: "<file>:<line>:<col>: <key>: unknown key (expected one of ...)".
  void check_unknown() const;
  // "key = value" lines of everything read, "# default" marking defaults.
  std::string resolved() const;
  const std::filesystem::path& path() const;

 private:
  std::shared_ptr<Context> ctx_;
};

}  // namespace gw::cfg
