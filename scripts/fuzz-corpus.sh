#!/usr/bin/env bash
# Seed corpora of the fuzz targets (docs/hardening.md): scripts/fuzz-corpus.sh BUILD
# writes BUILD/fuzz-seeds/<target>/ from the shipped data and small stage outputs made with
# BUILD's own executables. Rerunning it rebuilds them (a few minutes: the stage chain is coarse).
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
bin=$build/bin
out=$build/fuzz-seeds
rm -rf "$out"
mkdir -p "$out"/{toml,gdf,stl,h5,h5_raw}
cd "$src"

# ---- TOML: the first byte picks the reader (toml_readers[] in fuzz/toml_readers.h).
seed_toml() {  # kind file
  { printf "\\x$(printf %02x "$1")"; cat "$2"; } > "$out/toml/$1_$(echo "$2" | tr / _)"
}
for f in data/ships/*.toml; do seed_toml 0 "$f"; done
for f in data/study.toml data/smoke/study.toml data/ensemble/study.toml; do seed_toml 1 "$f"; done
for f in data/seastates.toml; do seed_toml 2 "$f"; done
for f in data/validation/*.toml; do seed_toml 3 "$f"; done
seed_toml 4 data/structure/cg47_bulwark.toml
seed_toml 5 data/structure/materials.toml

# ---- meshes: hand-made boxes (fuzz/seeds) and the shipped hulls, coarsely paneled.
cp fuzz/seeds/gdf/* "$out/gdf/"
cp fuzz/seeds/stl/* "$out/stl/"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for s in cg47 uscg378 container; do
  "$bin/motion" hydrostatics --ship "data/ships/$s.toml" --stations 10 --girth-below 4 --write-mesh "$out/gdf/$s.gdf" > /dev/null
  "$bin/motion" hydrostatics --ship "data/ships/$s.toml" --stations 10 --girth-below 4 --wetted --write-mesh "$out/gdf/${s}_wetted.gdf" > /dev/null
  "$bin/motion" hydrostatics --ship "data/ships/$s.toml" --stations 10 --girth-below 4 --write-mesh "$out/stl/$s.stl" > /dev/null
done

# ---- HDF5: one small file of each handoff type through the real stages (CG47, coarse mesh,
# 4 frequencies, 12 s in a regular head wave), for fuzz_h5_raw; fuzz_h5 builds its files itself and
# starts from one input per reader.
ship=data/ships/cg47.toml
"$bin/motion" hydro --ship $ship --stations 24 --girth 6 --n-omega 4 --omega-min 0.2 --omega-max 1.3 \
  --headings-deg 180 --out "$tmp/hydro.h5" > /dev/null 2>&1
"$bin/motion" rao --hydro "$tmp/hydro.h5" --speed-kn 10 --headings-deg 180 --out "$tmp/rao.h5" > /dev/null 2>&1
"$bin/motion" run -q --ship $ship --hydro "$tmp/hydro.h5" --regular-wave-m 2 --omega 0.7 --heading-deg 180 \
  --speed-kn 10 --duration-s 12 --dt-s 0.5 --out "$tmp/motion.h5" > /dev/null 2>&1
"$bin/relmotion" --motion "$tmp/motion.h5" --out "$tmp/relmotion.h5" > /dev/null 2>&1
"$bin/deckflow" --ship $ship --motion "$tmp/motion.h5" --cells 400 --field-every 8 --out "$tmp/deckflow.h5" > /dev/null 2>&1
"$bin/loads" --deckflow "$tmp/deckflow.h5" --out "$tmp/loads.h5" > /dev/null 2>&1
for f in hydro rao motion relmotion deckflow loads; do cp "$tmp/$f.h5" "$out/h5_raw/$f.h5"; done
for k in 0 1 2 3 4; do head -c 512 /dev/zero | tr '\0' "\\$(printf %03o $((k + 1)))" | { printf "\\x$(printf %02x $k)"; cat; } > "$out/h5/reader$k"; done
du -sh "$out"/* >&2
