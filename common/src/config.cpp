#include "gw/config.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gw/errors.h"

namespace gw::cfg {

struct Context {
  std::filesystem::path path;
  toml::table doc;
  std::set<const toml::node*> consumed;
  std::map<const toml::table*, std::set<std::string>> known;
  std::vector<std::string> resolved;
};

namespace {
std::string where(const Context& c, const toml::node* n) {
  auto src = n ? n->source() : toml::source_region{};
  if (src.begin.line == 0) return c.path.string();
  return fmt::format("{}:{}:{}", c.path.string(), src.begin.line, src.begin.column);
}
std::string range_text(double lo, double hi, const std::string& unit) {
  std::string u = unit == "1" || unit.empty() ? "" : " " + unit;
  if (std::isinf(lo) && std::isinf(hi)) return "a finite number" + (u.empty() ? "" : " (in" + u + ")");
  if (std::isinf(hi)) return fmt::format("a number >= {}{}", lo, u);
  if (std::isinf(lo)) return fmt::format("a number <= {}{}", hi, u);
  return fmt::format("a number in [{}, {}]{}", lo, hi, u);
}
std::string fmtnum(double v) { return fmt::format("{}", v); }

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> d(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t prev = d[0];
    d[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}
}  // namespace

Table::Table(const toml::table* t, std::shared_ptr<Context> ctx, std::string prefix)
    : t_(t), ctx_(std::move(ctx)), prefix_(std::move(prefix)) {}

std::string Table::field(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
const std::string& Table::file() const {
  static thread_local std::string s;
  s = ctx_->path.string();
  return s;
}

void Table::fail(const std::string& key, const std::string& expected) const {
  const toml::node* n = t_ ? t_->get(key) : nullptr;
  std::string hint;
  if (!n && t_) {
    // A required key is missing: a near-miss among the keys nobody asked for is likely a typo.
    const auto& known = ctx_->known[t_];
    for (auto&& [k, v] : *t_) {
      std::string other(k.str());
      if (known.count(other) || edit_distance(other, key) > 2) continue;
      auto src = v.source();
      hint = fmt::format(" (did you mean '{}' at line {}?)", other, src.begin.line);
      break;
    }
  }
  throw BadInput(where(*ctx_, n), field(key), expected + hint);
}

const toml::node* Table::get(const std::string& key) const {
  ctx_->known[t_].insert(key);
  const toml::node* n = t_->get(key);
  if (n) ctx_->consumed.insert(n);
  return n;
}

void Table::record(const std::string& key, const std::string& value, bool is_default) const {
  ctx_->resolved.push_back(field(key) + " = " + value + (is_default ? "  # default" : ""));
}

bool Table::has(const std::string& key) const {
  ctx_->known[t_].insert(key);
  return t_->contains(key);
}

double Table::number(const std::string& key, double lo, double hi, const std::string& unit) const {
  const toml::node* n = get(key);
  if (!n) fail(key, "missing; expected " + range_text(lo, hi, unit));
  std::optional<double> v;
  if (auto d = n->as_floating_point()) v = d->get();
  else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
  if (!v) throw BadInput(where(*ctx_, n), field(key), "expected " + range_text(lo, hi, unit) + ", got a " +
                                                          std::string(toml::impl::node_type_friendly_names[(int)n->type()]));
  if (!std::isfinite(*v) || *v < lo || *v > hi)
    throw BadInput(where(*ctx_, n), field(key), fmt::format("{} is out of range; expected {}", *v, range_text(lo, hi, unit)));
  record(key, fmtnum(*v), false);
  return *v;
}

double Table::number_or(const std::string& key, double def, double lo, double hi, const std::string& unit) const {
  if (!t_->contains(key)) {
    ctx_->known[t_].insert(key);
    record(key, fmtnum(def), true);
    return def;
  }
  return number(key, lo, hi, unit);
}

int64_t Table::integer(const std::string& key, int64_t lo, int64_t hi) const {
  const toml::node* n = get(key);
  if (!n) fail(key, fmt::format("missing; expected an integer in [{}, {}]", lo, hi));
  auto i = n->as_integer();
  if (!i) throw BadInput(where(*ctx_, n), field(key), fmt::format("expected an integer in [{}, {}]", lo, hi));
  if (i->get() < lo || i->get() > hi)
    throw BadInput(where(*ctx_, n), field(key), fmt::format("{} is out of range; expected an integer in [{}, {}]", i->get(), lo, hi));
  record(key, std::to_string(i->get()), false);
  return i->get();
}

int64_t Table::integer_or(const std::string& key, int64_t def, int64_t lo, int64_t hi) const {
  if (!t_->contains(key)) {
    ctx_->known[t_].insert(key);
    record(key, std::to_string(def), true);
    return def;
  }
  return integer(key, lo, hi);
}

bool Table::boolean(const std::string& key) const {
  const toml::node* n = get(key);
  if (!n) fail(key, "missing; expected true or false");
  auto b = n->as_boolean();
  if (!b) throw BadInput(where(*ctx_, n), field(key), "expected true or false");
  record(key, b->get() ? "true" : "false", false);
  return b->get();
}

bool Table::boolean_or(const std::string& key, bool def) const {
  if (!t_->contains(key)) {
    ctx_->known[t_].insert(key);
    record(key, def ? "true" : "false", true);
    return def;
  }
  return boolean(key);
}

std::string Table::string(const std::string& key) const {
  const toml::node* n = get(key);
  if (!n) fail(key, "missing; expected a string");
  auto s = n->as_string();
  if (!s) throw BadInput(where(*ctx_, n), field(key), "expected a string");
  record(key, "\"" + s->get() + "\"", false);
  return s->get();
}

std::string Table::string_or(const std::string& key, const std::string& def) const {
  if (!t_->contains(key)) {
    ctx_->known[t_].insert(key);
    record(key, "\"" + def + "\"", true);
    return def;
  }
  return string(key);
}

std::string Table::choice(const std::string& key, const std::vector<std::string>& choices,
                          const std::optional<std::string>& def) const {
  std::string list;
  for (auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  if (!t_->contains(key)) {
    if (!def) fail(key, "missing; expected one of: " + list);
    ctx_->known[t_].insert(key);
    record(key, "\"" + *def + "\"", true);
    return *def;
  }
  std::string v = string(key);
  for (auto& c : choices)
    if (c == v) return v;
  throw BadInput(where(*ctx_, t_->get(key)), field(key), "'" + v + "' is not one of: " + list);
}

std::vector<double> Table::numbers(const std::string& key, double lo, double hi, const std::string& unit,
                                   size_t min_count, size_t max_count) const {
  const toml::node* n = get(key);
  if (!n) fail(key, "missing; expected an array of " + range_text(lo, hi, unit));
  auto arr = n->as_array();
  if (!arr) throw BadInput(where(*ctx_, n), field(key), "expected an array of " + range_text(lo, hi, unit));
  if (arr->size() < min_count || arr->size() > max_count)
    throw BadInput(where(*ctx_, n), field(key),
                   fmt::format("has {} values; expected {} to {}", arr->size(), min_count,
                               max_count == SIZE_MAX ? std::string("any number") : std::to_string(max_count)));
  std::vector<double> out;
  std::string echo = "[";
  for (size_t i = 0; i < arr->size(); ++i) {
    const toml::node& e = (*arr)[i];
    std::optional<double> v;
    if (auto d = e.as_floating_point()) v = d->get();
    else if (auto k = e.as_integer()) v = static_cast<double>(k->get());
    std::string f = fmt::format("{}[{}]", field(key), i);
    if (!v) throw BadInput(where(*ctx_, &e), f, "expected " + range_text(lo, hi, unit));
    if (!std::isfinite(*v) || *v < lo || *v > hi)
      throw BadInput(where(*ctx_, &e), f, fmt::format("{} is out of range; expected {}", *v, range_text(lo, hi, unit)));
    out.push_back(*v);
    echo += (i ? ", " : "") + fmtnum(*v);
  }
  record(key, echo + "]", false);
  return out;
}

std::vector<double> Table::numbers_or(const std::string& key, const std::vector<double>& def, double lo, double hi,
                                      const std::string& unit) const {
  if (!t_->contains(key)) {
    ctx_->known[t_].insert(key);
    std::string echo = "[";
    for (size_t i = 0; i < def.size(); ++i) echo += (i ? ", " : "") + fmtnum(def[i]);
    record(key, echo + "]", true);
    return def;
  }
  return numbers(key, lo, hi, unit, 0);
}

std::vector<std::string> Table::strings(const std::string& key) const {
  const toml::node* n = get(key);
  if (!n) fail(key, "missing; expected an array of strings");
  auto arr = n->as_array();
  if (!arr) throw BadInput(where(*ctx_, n), field(key), "expected an array of strings");
  std::vector<std::string> out;
  std::string echo = "[";
  for (size_t i = 0; i < arr->size(); ++i) {
    auto s = (*arr)[i].as_string();
    if (!s) throw BadInput(where(*ctx_, &(*arr)[i]), fmt::format("{}[{}]", field(key), i), "expected a string");
    out.push_back(s->get());
    echo += std::string(i ? ", " : "") + "\"" + s->get() + "\"";
  }
  record(key, echo + "]", false);
  return out;
}

Table Table::table(const std::string& key) const {
  auto t = table_opt(key);
  if (!t) fail(key, "missing table [" + field(key) + "]");
  return *t;
}

std::optional<Table> Table::table_opt(const std::string& key) const {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  auto t = n->as_table();
  if (!t) throw BadInput(where(*ctx_, n), field(key), "expected a table");
  return Table(t, ctx_, field(key));
}

std::vector<Table> Table::tables(const std::string& key) const {
  const toml::node* n = get(key);
  std::vector<Table> out;
  if (!n) return out;
  auto arr = n->as_array();
  if (!arr) throw BadInput(where(*ctx_, n), field(key), "expected an array of tables [[" + field(key) + "]]");
  for (size_t i = 0; i < arr->size(); ++i) {
    auto t = (*arr)[i].as_table();
    if (!t) throw BadInput(where(*ctx_, &(*arr)[i]), fmt::format("{}[{}]", field(key), i), "expected a table");
    ctx_->consumed.insert(t);
    out.emplace_back(t, ctx_, fmt::format("{}[{}]", field(key), i));
  }
  return out;
}

CaseFile CaseFile::load(const std::filesystem::path& path) {
  CaseFile c;
  c.ctx_ = std::make_shared<Context>();
  c.ctx_->path = path;
  if (!std::filesystem::exists(path)) throw BadInput(path.string(), "file", "no such file");
  try {
    c.ctx_->doc = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw BadInput(fmt::format("{}:{}:{}", path.string(), e.source().begin.line, e.source().begin.column), "syntax",
                   std::string(e.description()));
  }
  return c;
}

CaseFile CaseFile::parse(const std::string& text, const std::string& name) {
  CaseFile c;
  c.ctx_ = std::make_shared<Context>();
  c.ctx_->path = name;
  try {
    c.ctx_->doc = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw BadInput(fmt::format("{}:{}:{}", name, e.source().begin.line, e.source().begin.column), "syntax",
                   std::string(e.description()));
  }
  return c;
}

Table CaseFile::root() const { return Table(&ctx_->doc, ctx_, ""); }
const std::filesystem::path& CaseFile::path() const { return ctx_->path; }

namespace {
void walk(const Context& c, const toml::table& t, const std::string& prefix) {
  auto known_it = c.known.find(&t);
  for (auto&& [k, v] : t) {
    std::string key(k.str());
    std::string f = prefix.empty() ? key : prefix + "." + key;
    if (!c.consumed.count(&v)) {
      std::string list;
      if (known_it != c.known.end())
        for (auto& s : known_it->second) list += (list.empty() ? "" : ", ") + s;
      throw BadInput(where(c, &v), f, "unknown key" + (list.empty() ? std::string() : " (expected one of: " + list + ")"));
    }
    if (auto sub = v.as_table()) walk(c, *sub, f);
    if (auto arr = v.as_array())
      for (size_t i = 0; i < arr->size(); ++i)
        if (auto st = (*arr)[i].as_table()) walk(c, *st, fmt::format("{}[{}]", f, i));
  }
}
}  // namespace

void CaseFile::check_unknown() const { walk(*ctx_, ctx_->doc, ""); }

std::string CaseFile::resolved() const {
  std::ostringstream o;
  o << "# resolved inputs from " << ctx_->path.string() << "\n";
  for (auto& l : ctx_->resolved) o << l << "\n";
  return o.str();
}

}  // namespace gw::cfg
