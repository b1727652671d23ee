#!/usr/bin/env bash
# The main job on the embedded default scenario: the quick algorithm comparison study
# (experiments/studies/comparison.toml, [quick] variant: references, scripted policies, TransSAC and
# SAC trained 20 000 steps, every offline solver in clairvoyant and planned mode) as a resumable
# sweep into a SQLite result store, its comparison table printed by `ssmc report`, and every figure
# drawn from the store by the notebooks. 9 to 22 minutes on 2 cores after the build
# (README).
# Outputs under out/main-job/: results.db, report/ (Markdown, CSV, JSON), figures/ (PNG, PDF, index.html).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)
phase() { echo "main job: $1 took $((SECONDS - started)) s"; started=$SECONDS; }
started=$SECONDS
cmake --preset release > /dev/null
# The program, and the Python module the figures' notebooks read the store with.
cmake --build --preset release -j"$jobs" --target ssmc ssmc_python
phase "build"
ssmc=build/release/experiments/ssmc
out=out/main-job
mkdir -p "$out"
"$ssmc" sweep experiments/studies/comparison.toml --quick --db "$out/results.db" --jobs "$jobs"
phase "sweep"
"$ssmc" report --db "$out/results.db" --out "$out/report"
phase "report"
bash scripts/make-figures.sh "$out/results.db" "$out/figures"
phase "figures"
echo "main job: tables in $out/report, figures in $out/figures (open $out/figures/index.html)"
