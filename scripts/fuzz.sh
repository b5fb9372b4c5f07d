#!/usr/bin/env bash
# Runs libFuzzer targets one after another (docs/hardening.md): scripts/fuzz.sh BUILD SECONDS OUT TARGET...
# Per target: the seed corpus BUILD/fuzz-seeds/TARGET (read only), the growing corpus
# OUT/corpus/TARGET, crash/leak/timeout inputs in OUT/crashes/TARGET/, the log in OUT/TARGET.log.
# Fork mode with -ignore_crashes keeps a run going past its first finding, so one run collects
# them all; the exit status is 1 when any target left an input in its crashes folder.
set -euo pipefail
build=$1 secs=$2 out=$3
shift 3
found=0
for t in "$@"; do
  mkdir -p "$out/corpus/$t" "$out/crashes/$t"
  echo "fuzz: $t for ${secs} s (log $out/$t.log)" >&2
  # -rss_limit_mb: a reader needing more than 2 GB for a small input is itself a finding.
  # fuzz_h5_raw: libhdf5's own bugs are suppressed (fuzz/h5_raw.*.supp), and a huge allocation it
  # attempts from a corrupt size field returns NULL (which libhdf5 handles) instead of aborting.
  env=()
  if [ "$t" = h5_raw ]; then
    supp=$(cd "$(dirname "$0")/../fuzz" && pwd)/h5_raw
    env=(ASAN_OPTIONS="suppressions=$supp.asan.supp:allocator_may_return_null=1" LSAN_OPTIONS="suppressions=$supp.lsan.supp")
  fi
  env "${env[@]}" "$build/bin/fuzz_$t" -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
    -max_total_time="$secs" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/crashes/$t/" "$out/corpus/$t" "$build/fuzz-seeds/$t" > "$out/$t.log" 2>&1 || true
  n=$(find "$out/crashes/$t" -type f | wc -l)
  stats=$(grep -E '^#[0-9]+' "$out/$t.log" | tail -1 || true)
  echo "fuzz: $t: $n input(s) in $out/crashes/$t; last status: $stats" >&2
  [ "$n" -eq 0 ] || found=1
done
exit $found
