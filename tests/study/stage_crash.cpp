// Crash safety (issue 12): the smoke study through make, with `motion run` and then `deckflow`
// of the selected case killed by SIGKILL while they write their output (once their NAME.tmp
// holds a third of the output's size, seen through inotify). Asserts that make fails and no output stands
// under its final name, that no product file of the study ever appeared under its final name
// except by a rename (inotify: created directly = a partial file could have been seen there),
// that every product is a complete greenwater file the moment it appears, and that rerunning
// make gives results identical to an uninterrupted run (scripts/archive.py digest: every
// dataset and attribute, provenance times aside) with no .tmp left over.
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cstring>
#include <set>
#include <vector>

#include "gw/errors.h"
#include "gw/h5.h"
#include "helpers.h"

using namespace gw_study_test;

namespace {

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

// The schema of a product of the study DAG, by its file name ("" if not HDF5).
std::string schema_of(const std::string& name) {
  if (!ends_with(name, ".h5")) return "";
  for (const char* s : {"motion_linear", "motion", "relmotion_linear", "relmotion", "deckflow", "loads", "structcheck",
                        "hydro"})
    if (name == std::string(s) + ".h5")
      return std::string("greenwater.") + (std::string(s) == "motion_linear"      ? "motion"
                                           : std::string(s) == "relmotion_linear" ? "relmotion"
                                                                                  : s);
  if (name.rfind("rao_u", 0) == 0) return "greenwater.rao";
  return "";
}

// A product a stage writes (where a partial file would mislead the next stage or make).
bool is_product(const std::string& name) {
  return ends_with(name, ".h5") || ends_with(name, ".csv") || ends_with(name, ".xdmf") || name == "selection.toml" ||
         name == "hydrostatics.txt";
}

// Every argument of a process, or empty if it is gone.
std::vector<std::string> cmdline(pid_t pid) {
  std::string s = read("/proc/" + std::to_string(pid) + "/cmdline");
  std::vector<std::string> args;
  for (size_t a = 0, b; a < s.size(); a = b + 1) {
    b = s.find('\0', a);
    if (b == std::string::npos) b = s.size();
    args.push_back(s.substr(a, b - a));
  }
  return args;
}

// make in the background, watched: every directory under runs through inotify; optionally the
// tool writing `kill_out` is killed by SIGKILL once kill_out + ".tmp" holds kill_at bytes.
struct WatchedMake {
  explicit WatchedMake(std::string r, std::string out = "", std::string tool = "", uintmax_t at = 0)
      : runs(std::move(r)), kill_out(std::move(out)), kill_tool(std::move(tool)), kill_at(at) {}
  std::string runs, kill_out, kill_tool;
  uintmax_t kill_at = 0;
  uintmax_t tmp_bytes_at_kill = 0;
  std::vector<std::string> violations;  // products created under their final name, or incomplete
  int appeared = 0;                     // products that appeared by rename, each checked complete
  bool killed = false;

  int run(const std::string& args, double* seconds) {
    const int in = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    EXPECT_GE(in, 0);
    std::map<int, std::string> dirs;
    auto watch = [&](const std::string& d) {
      const int wd = inotify_add_watch(in, d.c_str(), IN_CREATE | IN_MOVED_TO | IN_MODIFY | IN_ONLYDIR);
      if (wd >= 0) dirs[wd] = d;
    };
    fs::create_directories(runs);
    watch(runs);
    for (const auto& e : fs::recursive_directory_iterator(runs))
      if (e.is_directory()) watch(e.path().string());
    const std::string log = runs + "/../make.log";
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t make = fork();
    if (make == 0) {
      const std::string cmd = "cd " + quote(src) + " && exec make --no-print-directory -f Makefile.pipeline BIN=" +
                              quote(bin) + " RUNS=" + quote(runs) + " STUDY=" + smoke_study + " " + args + " >" +
                              quote(log) + " 2>&1";
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    pid_t tool = -1;
    auto last_scan = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    int status = 0;
    for (;;) {
      // The tool is found by its command line (BIN/<tool> ... --out kill_out) well before it
      // writes, so the kill below is one system call after inotify reports the .tmp.
      if (!kill_out.empty() && !killed && tool < 0 &&
          std::chrono::steady_clock::now() - last_scan > std::chrono::milliseconds(50)) {
        last_scan = std::chrono::steady_clock::now();
        for (const auto& p : fs::directory_iterator("/proc")) {
          const std::string n = p.path().filename();
          if (n.find_first_not_of("0123456789") != std::string::npos) continue;
          const auto a = cmdline(std::stoi(n));
          if (a.empty() || a[0] != bin + "/" + kill_tool) continue;
          for (size_t i = 0; i + 1 < a.size(); ++i)
            if (a[i] == "--out" && a[i + 1] == kill_out) tool = std::stoi(n);
        }
      }
      pollfd pfd{in, POLLIN, 0};
      poll(&pfd, 1, 10);
      alignas(inotify_event) char buf[16384];
      for (ssize_t len; (len = ::read(in, buf, sizeof buf)) > 0;) {
        for (char* p = buf; p < buf + len;) {
          const auto* ev = reinterpret_cast<const inotify_event*>(p);
          p += sizeof(inotify_event) + ev->len;
          if (!ev->len || !dirs.count(ev->wd)) continue;
          const std::string name = ev->name, path = dirs[ev->wd] + "/" + name;
          if (ev->mask & IN_ISDIR) {
            if (ev->mask & IN_CREATE) watch(path);
            continue;
          }
          if ((ev->mask & IN_MODIFY) && !killed && tool > 0 && path == kill_out + ".tmp") {
            std::error_code ec;
            const uintmax_t n = fs::file_size(path, ec);
            if (!ec && n >= kill_at) {
              ::kill(tool, SIGKILL);
              killed = true;
              tmp_bytes_at_kill = n;
            }
          }
          // (summary.py builds its directory as .summary.tmp.* and renames it whole)
          if ((ev->mask & IN_CREATE) && is_product(name) && dirs[ev->wd].find(".tmp") == std::string::npos)
            violations.push_back(path + " was created under its final name");
          if ((ev->mask & IN_MOVED_TO) && !schema_of(name).empty()) {
            ++appeared;
            try {
              gw::h5::Reader r(path, schema_of(name), 1);
              if (!r.checksummed()) violations.push_back(path + " has no checksums");
            } catch (const gw::BadFile& e) {
              // Renamed again since (make's next stage cannot have read it yet either) is fine.
              if (fs::exists(path)) violations.push_back(path + " incomplete when it appeared: " + e.what());
            }
          }
        }
      }
      if (waitpid(make, &status, WNOHANG) == make) break;
    }
    close(in);
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

std::string digest(const std::string& runs) {
  const Result d = sh("/usr/bin/python3 scripts/archive.py digest " + quote(runs));
  EXPECT_EQ(d.code, 0) << d.out;
  return d.out;
}

std::vector<std::string> leftover_tmp(const std::string& runs) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(runs))
    if (e.is_regular_file() && ends_with(e.path().string(), ".tmp")) v.push_back(e.path().string());
  return v;
}

}  // namespace

TEST(Crash, KilledWhileWritingThenRerunIsIdenticalToUninterrupted) {
  const std::string dir = test_dir("crash"), runs = dir + "/runs";
  const std::string cdir = runs + "/" + selected_case;
  double s = 0;

  // The uninterrupted run, watched too.
  WatchedMake ref(runs);
  ASSERT_EQ(ref.run("-j2 all-cases", &s), 0) << read(dir + "/make.log");
  std::printf("uninterrupted smoke study: %.1f s, %d HDF5 products appeared, each complete\n", s, ref.appeared);
  for (const auto& v : ref.violations) ADD_FAILURE() << v;
  const std::string reference = digest(runs);
  ASSERT_NE(reference.find(selected_case + "/deckflow.h5"), std::string::npos) << reference;

  // motion run, then deckflow, killed with a third of their output written; a retry if the
  // kill came after the rename (the watcher is a process among others on a loaded machine).
  std::map<std::string, uintmax_t> size;
  for (const char* f : {"motion.h5", "deckflow.h5"}) size[f] = fs::file_size(cdir + "/" + f);
  fs::remove(cdir + "/motion.h5");
  for (const auto& [tool, out] : {std::pair{std::string("motion"), cdir + "/motion.h5"},
                                  std::pair{std::string("deckflow"), cdir + "/deckflow.h5"}}) {
    bool done = false;
    for (int attempt = 0; attempt < 3 && !done; ++attempt) {
      // deckflow.h5 of the first run stands while deckflow rewrites it: it must stay as it was.
      const bool had_old = fs::exists(out);
      const auto old_time = had_old ? fs::last_write_time(out) : fs::file_time_type{};
      const uintmax_t total = size[fs::path(out).filename().string()];
      WatchedMake w(runs, out, tool, total / 3);
      const int code = w.run("-j1 all-cases", &s);
      for (const auto& v : w.violations) ADD_FAILURE() << v;
      ASSERT_TRUE(w.killed) << tool << " was not seen writing " << out << ".tmp\n" << read(dir + "/make.log");
      if (code == 0 || !fs::exists(out + ".tmp")) {
        std::printf("%s: the kill came after the rename, again\n", tool.c_str());
        fs::remove(out);
        continue;
      }
      done = true;
      EXPECT_NE(code, 0) << read(dir + "/make.log");
      if (had_old && fs::exists(out))
        EXPECT_EQ(fs::last_write_time(out), old_time) << out << " changed although " << tool << " was killed";
      else
        EXPECT_FALSE(fs::exists(out)) << out << " stands after " << tool << " was killed";
      std::printf("%s killed while writing: %ju of %ju bytes of %s.tmp written (%.1f s), make exit %d; %s\n",
                  tool.c_str(), w.tmp_bytes_at_kill, total, fs::path(out).filename().c_str(), s, code,
                  had_old ? (fs::exists(out) ? "the previous file stands unchanged" : "the previous file was removed")
                          : "no file under the final name");
    }
    ASSERT_TRUE(done) << tool << ": could not kill it while writing in 3 attempts";
  }

  // make again: the killed stages rerun, their leftovers are overwritten, the rest catches up.
  WatchedMake again(runs);
  ASSERT_EQ(again.run("-j2 all-cases", &s), 0) << read(dir + "/make.log");
  for (const auto& v : again.violations) ADD_FAILURE() << v;
  std::printf("rerun after the kills: %.1f s\n", s);
  EXPECT_EQ(leftover_tmp(runs), std::vector<std::string>{});
  EXPECT_EQ(digest(runs), reference);
}
