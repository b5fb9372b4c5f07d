// Determinism of the study: the smoke study from empty at -j1 and -j2, each twice (once with
// one OpenMP thread per stage), gives identical HDF5 datasets and attributes (provenance
// times, host and input digests aside) and identical tables: scripts/archive.py digest.
// In the sanitizer build two of the four runs (see below).
#include <vector>

#include "helpers.h"

using namespace gw_study_test;

TEST(Determinism, SmokeStudyIdenticalAtJ1AndJ2Twice) {
  const std::string dir = test_dir("determinism"), runs = dir + "/runs";
#if defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer (make test-sanitize, docs/hardening.md) one smoke study takes several
  // minutes on 2 cores, four overran the time limit; two runs that differ in both make's and
  // OpenMP's parallelism keep the comparison. Memory errors of the chain are the Pipeline test's.
  const std::vector<std::string> how = {"-j2", "-j1 OMP_NUM_THREADS=1"};
#else
  const std::vector<std::string> how = {"-j1", "-j2", "-j1 OMP_NUM_THREADS=1", "-j2"};
#endif
  std::vector<std::string> digests;
  for (const auto& h : how) {
    fs::remove_all(runs);
    const auto sp = h.find(' ');
    const std::string jobs = h.substr(0, sp), env = sp == std::string::npos ? "" : h.substr(sp + 1);
    const Result r = sh((env.empty() ? "" : "export " + env + "; ") + "make --no-print-directory -f Makefile.pipeline BIN=" +
                        quote(bin) + " RUNS=" + quote(runs) + " STUDY=" + smoke_study + " " + jobs + " all-cases");
    ASSERT_EQ(r.code, 0) << h << ":\n" << r.out;
    std::printf("smoke study %s: %.1f s wall\n", h.c_str(), r.seconds);
    const Result dg = sh("/usr/bin/python3 scripts/archive.py digest " + quote(runs));
    ASSERT_EQ(dg.code, 0) << dg.out;
    digests.push_back(dg.out);
  }
  // The digest covers every product kind of the chain.
  for (const char* f : {"motion.h5", "relmotion.h5", "relmotion_linear.h5", "deckflow.h5", "loads.h5",
                        "structcheck.h5", "hydro.h5", "table4.csv", "table6.csv", "summary.md"})
    EXPECT_NE(digests[0].find(f), std::string::npos) << f << " not in the digest:\n" << digests[0];
  for (size_t i = 1; i < digests.size(); ++i) EXPECT_EQ(digests[i], digests[0]) << how[i] << " vs " << how[0];
}
