#!/usr/bin/env bash
# Per-stage wall and CPU-time totals of a study from its logs (runs/<case>/log.<stage>,
# runs/ships/<ship>/log.<stage>, runs/log.summary; footer `stage_status=N elapsed_s=S` by
# scripts/run-stage.sh, with cpu_s=C since 2026-12), for the cases and ships of runs/cases.mk only (not a nested runs
# directory such as runs/smoke):
#   scripts/stage-times.sh [RUNS]      -> stage, runs, total_s, max_s, cpu_s (sorted by total)
set -euo pipefail
runs=${1:-runs}
mk="$runs/cases.mk"
[ -f "$mk" ] || { echo "stage-times: $mk: no such file (run the study first)" >&2; exit 3; }
cases=$(sed -n 's/^CASES := //p' "$mk")
ships=$(sed -n 's/^SHIPS := //p' "$mk")
{
  for c in $cases; do ls "$runs/$c"/log.* 2>/dev/null || true; done
  for s in $ships; do ls "$runs/ships/$s"/log.* 2>/dev/null || true; done
  ls "$runs/log.summary" 2>/dev/null || true
} | tr '\n' '\0' |
  xargs -0 -r awk '
    FNR == 1 { n = split(FILENAME, p, "/"); st = p[n]; sub(/^log\./, "", st); sub(/^rao_u.*/, "rao", st) }
    /^stage_status=/ {
      split($2, e, "="); t[st] += e[2]; c[st]++; if (e[2] > m[st]) m[st] = e[2]; all += e[2]
      if (NF >= 3) { split($3, q, "="); u[st] += q[2]; allu += q[2] }
    }
    END {
      printf "%-18s %5s %10s %9s %10s\n", "stage", "runs", "total_s", "max_s", "cpu_s"
      for (s in t) printf "%-18s %5d %10.1f %9.1f %10.1f\n", s, c[s], t[s], m[s], u[s] | "sort -k3,3nr"
      close("sort -k3,3nr")
      printf "%-18s %5s %10.1f %9s %10.1f\n", "all stages", "", all, "", allu
    }'
