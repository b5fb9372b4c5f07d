// The malformed-input corpus (issue 12; tests/bad_input/README.md): every case directory under
// tests/bad_input/cases holds an expect.toml that says how to build its bad inputs and run a
// real executable on them, and what must come out. Each case is run and must give
//   - the exit code documented in docs/exit-codes.md under the case's name for it (never 0,
//     never a signal, never a time-out),
//   - exactly one line on stderr besides log warnings: "<tool>: error: ..." containing every
//     expected substring (the file, the field or dataset, what was expected),
//   - an output directory that is empty afterwards (no output, no NAME.tmp).
// Good HDF5 files to break are made first by running the stages on the tiny study in
// tests/bad_input/fixtures (fixtures.toml); bad ones are derived from them per case.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path src_dir = GW_SOURCE_DIR;
const fs::path corpus = src_dir / "tests/bad_input";
const fs::path tmp_root = fs::path(GW_BINARY_DIR) / "test-tmp" / "bad_input_corpus";

using Vars = std::map<std::string, std::string>;

std::string expand(std::string s, const Vars& v) {
  for (const auto& [k, val] : v) {
    const std::string key = "{" + k + "}";
    for (size_t p = s.find(key); p != std::string::npos; p = s.find(key, p + val.size())) s.replace(p, key.size(), val);
  }
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Exit-code names -> numbers from the table in docs/exit-codes.md, so the cases are checked
// against what the documentation says, not against a copy of it.
std::map<std::string, int> documented_exit_codes() {
  std::map<std::string, int> m;
  std::istringstream in(slurp(src_dir / "docs/exit-codes.md"));
  std::regex row(R"(^\|\s*(\d+)\s*\|\s*([a-z_]+)\s*\|)");
  std::smatch mt;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, mt, row)) m[mt[2]] = std::stoi(mt[1]);
  return m;
}

struct Outcome {
  bool signaled = false;
  int code = -1;
  std::string err;
};

Outcome run_shell(const std::string& cmd, const fs::path& cwd, const fs::path& err_file) {
  // timeout: a stage that accepts a bad input and starts a long computation fails the case
  // instead of hanging the suite (timeout's own code 124 is no documented code).
  const std::string full = "cd '" + cwd.string() + "' && timeout 60 " + cmd + " >/dev/null 2>'" + err_file.string() + "'";
  const int st = std::system(full.c_str());
  Outcome o;
  o.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  // 124: timeout's own; > 128: the shell's report of a signal.
  o.signaled = st == -1 || WIFSIGNALED(st) || o.code == 124 || o.code > 128;
  o.err = slurp(err_file);
  return o;
}

// ---- HDF5 edits of a derived input --------------------------------------------------------

struct H5File {
  hid_t id;
  explicit H5File(hid_t i) : id(i) {}
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
};

void h5_set_attr(hid_t f, const toml::table& t, std::string& why) {
  const std::string obj = t["object"].value_or(std::string("/")), name = t["name"].value_or(std::string());
  hid_t o = H5Oopen(f, obj.c_str(), H5P_DEFAULT);
  if (o < 0) {
    why = "no object " + obj;
    return;
  }
  if (H5Aexists(o, name.c_str()) > 0) H5Adelete(o, name.c_str());
  hid_t sp = H5Screate(H5S_SCALAR);
  if (auto s = t["value"].value<std::string>()) {
    hid_t ty = H5Tcopy(H5T_C_S1);
    H5Tset_size(ty, std::max<size_t>(1, s->size()));
    hid_t a = H5Acreate2(o, name.c_str(), ty, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, ty, s->c_str());
    H5Aclose(a);
    H5Tclose(ty);
  } else {
    const double v = t["value"].value_or(0.0);
    hid_t a = H5Acreate2(o, name.c_str(), H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
  }
  H5Sclose(sp);
  H5Oclose(o);
}

// Overwrites every element of an existing dataset with one value (converted to its type).
void h5_fill(hid_t f, const toml::table& t, std::string& why) {
  const std::string path = t["dataset"].value_or(std::string());
  hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (d < 0) {
    why = "no dataset " + path;
    return;
  }
  hid_t sp = H5Dget_space(d);
  std::vector<double> buf(static_cast<size_t>(std::max<hssize_t>(1, H5Sget_simple_extent_npoints(sp))),
                          t["value"].value_or(0.0));
  if (H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0) why = "cannot fill " + path;
  H5Sclose(sp);
  H5Dclose(d);
}

// (Re)creates a dataset of doubles with the given values and dims (default: 1-D).
void h5_write(hid_t f, const toml::table& t, std::string& why) {
  const std::string path = t["dataset"].value_or(std::string());
  std::vector<double> v;
  if (auto a = t["values"].as_array())
    for (auto& e : *a) v.push_back(e.value_or(0.0));
  std::vector<hsize_t> dims;
  if (auto a = t["dims"].as_array())
    for (auto& e : *a) dims.push_back(static_cast<hsize_t>(e.value_or(int64_t{0})));
  if (dims.empty()) dims.push_back(v.size());
  if (H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(f, path.c_str(), H5P_DEFAULT);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t sp = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(f, path.c_str(), H5T_IEEE_F64LE, sp, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (d < 0) why = "cannot create " + path;
  else if (!v.empty()) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  if (d >= 0) H5Dclose(d);
  H5Sclose(sp);
  H5Pclose(lcpl);
}

// One derived input file in the case's work directory; returns "" or what went wrong.
std::string make_input(const toml::table& in, const Vars& vars, const fs::path& work) {
  const std::string name = in["name"].value_or(std::string());
  if (name.empty()) return "[[input]] without name";
  const fs::path dst = work / name;
  fs::create_directories(dst.parent_path());
  if (auto from = in["from"].value<std::string>()) {
    const fs::path f = expand(*from, vars);
    if (!fs::exists(f)) return "input " + name + ": no file " + f.string();
    std::string text = slurp(f);
    if (auto reps = in["replace"].as_array())
      for (auto& r : *reps) {
        auto pair = r.as_array();
        if (!pair || pair->size() != 2) return "input " + name + ": replace entries are [from, to] pairs";
        const std::string a = expand((*pair)[0].value_or(std::string()), vars);
        const std::string b = expand((*pair)[1].value_or(std::string()), vars);
        size_t p = text.find(a);
        if (p == std::string::npos) return "input " + name + ": '" + a + "' not found in " + f.string();
        for (; p != std::string::npos; p = text.find(a, p + b.size())) text.replace(p, a.size(), b);
      }
    std::ofstream(dst, std::ios::binary) << text;
  } else if (auto text = in["text"].value<std::string>()) {
    std::ofstream(dst, std::ios::binary) << expand(*text, vars);
  } else if (auto hex = in["bytes_hex"].value<std::string>()) {
    std::string b;
    for (size_t i = 0; i + 1 < hex->size(); i += 2) b.push_back(static_cast<char>(std::stoi(hex->substr(i, 2), nullptr, 16)));
    std::ofstream(dst, std::ios::binary) << b;
  } else if (in["h5_new"].value_or(false)) {
    hid_t f = H5Fcreate(dst.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0) return "input " + name + ": cannot create HDF5 file";
    H5Fclose(f);
  } else {
    return "input " + name + ": needs from, text, bytes_hex or h5_new";
  }
  // HDF5 edits, in a fixed order: writes, fills, deletions, renames, attributes.
  const bool edits = in.contains("h5_write") || in.contains("h5_fill") || in.contains("h5_delete") ||
                     in.contains("h5_rename") || in.contains("h5_set_attr");
  if (edits) {
    H5File f(H5Fopen(dst.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    if (f.id < 0) return "input " + name + ": not an HDF5 file to edit";
    std::string why;
    auto each = [&](const char* key, auto fn) {
      if (auto a = in[key].as_array())
        for (auto& e : *a)
          if (auto t = e.as_table()) fn(f.id, *t, why);
    };
    each("h5_write", h5_write);
    each("h5_fill", h5_fill);
    if (auto a = in["h5_delete"].as_array())
      for (auto& e : *a) {
        const std::string p = e.value_or(std::string());
        if (H5Ldelete(f.id, p.c_str(), H5P_DEFAULT) < 0) why = "cannot delete " + p;
      }
    if (auto a = in["h5_rename"].as_array())
      for (auto& e : *a) {
        auto pair = e.as_array();
        if (!pair || pair->size() != 2) continue;
        const std::string x = (*pair)[0].value_or(std::string()), y = (*pair)[1].value_or(std::string());
        if (H5Lmove(f.id, x.c_str(), f.id, y.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0) why = "cannot rename " + x;
      }
    each("h5_set_attr", h5_set_attr);
    if (!why.empty()) return "input " + name + ": " + why;
  }
  // Truncation last: a fraction (0, 1) of the bytes, or a byte count.
  if (auto frac = in["truncate"].value<double>()) {
    const auto size = fs::file_size(dst);
    const double keep = *frac < 1 ? std::floor(*frac * static_cast<double>(size)) : *frac;
    fs::resize_file(dst, static_cast<uintmax_t>(keep));
  }
  return "";
}

std::vector<std::string> error_lines(const std::string& err) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string l; std::getline(in, l);) {
    if (l.empty() || l.find("] [warning] ") != std::string::npos) continue;  // spdlog warnings
    lines.push_back(l);
  }
  return lines;
}

std::vector<fs::path> list_files(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::exists(dir))
    for (auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path());
  return out;
}

struct Fixtures {
  std::string error;
  double seconds = 0;
};

// The good files of fixtures.toml, made once per test run in order.
Fixtures make_fixtures(const Vars& vars) {
  Fixtures r;
  const auto t0 = std::chrono::steady_clock::now();
  fs::remove_all(vars.at("fix"));
  fs::create_directories(vars.at("fix"));
  toml::table doc;
  try {
    doc = toml::parse_file((corpus / "fixtures/fixtures.toml").string());
  } catch (const toml::parse_error& e) {
    r.error = std::string("fixtures.toml: ") + std::string(e.description());
    return r;
  }
  if (auto arr = doc["fixture"].as_array())
    for (auto& e : *arr) {
      auto t = e.as_table();
      const std::string name = (*t)["name"].value_or(std::string());
      const std::string cmd = expand((*t)["command"].value_or(std::string()), vars);
      Outcome o = run_shell(cmd, vars.at("fix"), fs::path(vars.at("fix")) / (name + ".stderr"));
      if (o.code != 0 || o.signaled) {
        r.error = "fixture " + name + " failed (exit " + std::to_string(o.code) + "): " + cmd + "\n" + o.err;
        return r;
      }
    }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<fs::path> list_cases() {
  std::vector<fs::path> cases;
  for (auto& e : fs::recursive_directory_iterator(corpus / "cases"))
    if (e.is_regular_file() && e.path().filename() == "expect.toml") cases.push_back(e.path().parent_path());
  std::sort(cases.begin(), cases.end());
  return cases;
}

}  // namespace

TEST(BadInputCorpus, EveryCaseFailsCleanly) {
  const auto codes = documented_exit_codes();
  ASSERT_GE(codes.size(), 7u) << "exit-code table not found in docs/exit-codes.md";
  Vars base{{"bin", std::string(GW_BINARY_DIR) + "/bin"},
            {"src", src_dir.string()},
            {"data", (src_dir / "data").string()},
            {"fixtures", (corpus / "fixtures").string()},
            {"fix", (tmp_root / "fix").string()},
            {"python", "/usr/bin/python3"}};
  const Fixtures fx = make_fixtures(base);
  ASSERT_TRUE(fx.error.empty()) << fx.error;

  const auto cases = list_cases();
  // Issue 12 asks for at least 60; fewer means cases were lost (a glob or a move gone wrong).
  EXPECT_GE(cases.size(), 60u);
  const char* filter = std::getenv("GW_BAD_INPUT_FILTER");  // a regex on the case's path
  std::map<std::string, int> per_stage;
  const auto t0 = std::chrono::steady_clock::now();
  for (const fs::path& dir : cases) {
    const std::string id = fs::relative(dir, corpus / "cases").string();
    if (filter && !std::regex_search(id, std::regex(filter))) continue;
    SCOPED_TRACE("case " + id);
    toml::table ex;
    try {
      ex = toml::parse_file((dir / "expect.toml").string());
    } catch (const toml::parse_error& e) {
      ADD_FAILURE() << "expect.toml: " << e.description();
      continue;
    }
    const fs::path work = tmp_root / "cases" / id / "work", out = tmp_root / "cases" / id / "out";
    fs::remove_all(tmp_root / "cases" / id);
    fs::create_directories(work);
    fs::create_directories(out);
    Vars v = base;
    v["case"] = dir.string();
    v["work"] = work.string();
    v["out"] = out.string();

    bool inputs_ok = true;
    if (auto arr = ex["input"].as_array())
      for (auto& e : *arr)
        if (auto t = e.as_table()) {
          std::string why = make_input(*t, v, work);
          if (!why.empty()) {
            ADD_FAILURE() << why;
            inputs_ok = false;
          }
        }
    if (!inputs_ok) continue;

    const std::string exit_name = ex["exit"].value_or(std::string());
    auto want = codes.find(exit_name);
    if (want == codes.end() || want->second == 0) {
      ADD_FAILURE() << "expect.toml: exit = \"" << exit_name << "\" is not a non-zero code of docs/exit-codes.md";
      continue;
    }
    const std::string cmd = expand(ex["command"].value_or(std::string()), v);
    const Outcome o = run_shell(cmd, out, tmp_root / "cases" / id / "stderr");
    per_stage[id.substr(0, id.find('/'))] += 1;

    EXPECT_FALSE(o.signaled) << "killed by a signal or timed out: " << cmd << "\n" << o.err;
    EXPECT_EQ(o.code, want->second) << "expected exit " << want->second << " (" << exit_name << ")\n"
                                    << cmd << "\n" << o.err;
    const auto lines = error_lines(o.err);
    EXPECT_EQ(lines.size(), 1u) << "expected exactly one error line on stderr, got:\n" << o.err;
    if (!lines.empty()) {
      const std::string& l = lines.front();
      EXPECT_TRUE(std::regex_search(l, std::regex("^[a-z][a-z0-9.-]*: error: "))) << "not '<tool>: error: ...': " << l;
      if (auto subs = ex["stderr"].as_array())
        for (auto& s : *subs) {
          const std::string need = expand(s.value_or(std::string()), v);
          EXPECT_NE(l.find(need), std::string::npos) << "error line lacks '" << need << "':\n" << l;
        }
      if (auto re = ex["stderr_regex"].value<std::string>()) {
        EXPECT_TRUE(std::regex_search(l, std::regex(expand(*re, v)))) << "error line does not match /" << *re << "/:\n" << l;
      }
    }
    for (const auto& p : list_files(out)) ADD_FAILURE() << "left behind in the output directory: " << p.string();
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string summary;
  for (auto& [s, n] : per_stage) summary += " " + s + "=" + std::to_string(n);
  std::printf("bad-input corpus: %zu cases in %.1f s (fixtures %.1f s);%s\n", cases.size(), secs, fx.seconds,
              summary.c_str());
}
