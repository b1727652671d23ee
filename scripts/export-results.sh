#!/usr/bin/env bash
# Exports a result database into the repository's results/ folder, so that a reader can redraw every
# table and figure without running anything:
#   OUT/paper.db            a consistent snapshot of the database (SQLite's online backup, safe while
#                           a sweep is still writing), when it is at most SSMC_EXPORT_MAX_MB (20) MB;
#   OUT/paper.db.xz         else the snapshot xz-compressed, when that is at most that size
#                           (a snapshot over the limit first loses the front rows' decision vectors)
#                           (scripts/make-figures.sh reads it as it is)
#   OUT/report/             `ssmc report` of every experiment in it: Markdown, CSV, JSON; where a
#                           database copy is kept, without the per-run folders (fronts/,
#                           trajectories/) and curves.csv: megabytes that `ssmc report --db` of
#                           the copy rewrites
#   OUT/PROVENANCE.md       the commands, the commits, the machine, per experiment the cells done
#                           and the compute they took (sum of the cells' wall times)
# Usage: scripts/export-results.sh DB OUT [SWEEP-COMMAND ...]
#   SWEEP-COMMAND: the exact `ssmc sweep ...` lines that filled DB (quoted), copied into PROVENANCE.md.
# Redraw: ssmc report --db OUT/paper.db --out R; scripts/make-figures.sh OUT/paper.db F.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 DB OUT [SWEEP-COMMAND ...]" >&2
  exit 2
fi
here="$(cd "$(dirname "$0")/.." && pwd)"
db="$1"
out="$2"
shift 2
if [ ! -f "$db" ]; then
  echo "export-results: $db: no such result database" >&2
  exit 2
fi
ssmc="${SSMC:-$here/build/release/experiments/ssmc}"
max_mb="${SSMC_EXPORT_MAX_MB:-20}"
mkdir -p "$out"

snapshot="$(mktemp "$out/.paper.db.XXXXXX")"
trap 'rm -f "$snapshot" "$snapshot-wal" "$snapshot-shm"' EXIT
# Read-only: a connection that can write might, closing as the last one, checkpoint and remove the
# -wal file of a sweep that runs a build without the lock fix (docs/experiments.md).
sqlite3 -readonly "$db" ".backup '$snapshot'"
size_mb=$(( $(stat -c %s "$snapshot") / 1048576 ))
rm -rf "$out/report.new"
"$ssmc" report --db "$snapshot" --out "$out/report.new" > /dev/null
rm -rf "$out/report"
mv "$out/report.new" "$out/report"
rm -f "$out/paper.db" "$out/paper.db.xz"
# Over the limit: the copy leaves out the decision vectors of the front rows (extra `decision`, the
# swarm solvers' archives hold a hundred points of 160 values a run), which no table or figure
# reads; report/ above is of the whole database, and rerunning a cell gives them back.
slim=""
if [ "$size_mb" -gt "$max_mb" ]; then
  sqlite3 "$snapshot" "UPDATE fronts SET extras = json_remove(extras, '\$.decision')
                       WHERE json_extract(extras, '\$.decision') IS NOT NULL; VACUUM;"
  full_mb=$size_mb
  size_mb=$(( $(stat -c %s "$snapshot") / 1048576 ))
  slim=" without the front rows' decision vectors ($full_mb MB with them; no table or figure reads them, rerunning a cell writes them)"
fi
if [ "$size_mb" -le "$max_mb" ]; then
  cp "$snapshot" "$out/paper.db"
  kept="\`paper.db\` ($size_mb MB, a snapshot of the database$slim)"
else
  xz -T1 -6 -c "$snapshot" > "$out/paper.db.xz.new"
  xz_mb=$(( $(stat -c %s "$out/paper.db.xz.new") / 1048576 ))
  if [ "$xz_mb" -le "$max_mb" ]; then
    mv "$out/paper.db.xz.new" "$out/paper.db.xz"
    kept="\`paper.db.xz\` (the $size_mb MB snapshot of the database$slim, xz-compressed to $xz_mb MB; \`xz -dk\` it, or pass it to scripts/make-figures.sh as it is)"
  else
    rm -f "$out/paper.db.xz.new"
    kept="no database copy ($size_mb MB, $xz_mb MB compressed, is over SSMC_EXPORT_MAX_MB = $max_mb MB): the CSV of \`report/\` only"
  fi
fi

if [ -f "$out/paper.db" ] || [ -f "$out/paper.db.xz" ]; then
  rm -rf "$out"/report/*/fronts "$out"/report/*/trajectories "$out"/report/*/curves.csv
  kept="$kept, and \`report/\` without its per-run fronts/ and trajectories/ folders and its curves.csv (per-slot and training curves, megabytes per sweep; \`ssmc report --db\` of the copy writes them)"
else
  kept="$kept, and \`report/\` (\`ssmc report\` of it)"
fi

{
  echo "# Provenance of this export"
  echo
  echo "- exported: $(date -u +%Y-%m-%dT%H:%M:%SZ) from \`$db\` by \`scripts/export-results.sh\`"
  echo "- repository commit at export: \`$(git -C "$here" rev-parse HEAD)\`$(git -C "$here" diff --quiet HEAD -- . ':!results' || echo ' (with uncommitted changes)')"
  echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo "- kept: $kept"
  echo
  if [ $# -gt 0 ]; then
    echo "## Commands"
    echo
    echo '```'
    for c in "$@"; do echo "$c"; done
    echo '```'
    echo
  fi
  echo "## Cells and compute"
  echo
  echo "| experiment | cells registered | done | failed | compute (sum of cell wall times) |"
  echo "|---|---:|---:|---:|---:|"
  sqlite3 -readonly -separator ' | ' "$snapshot" "
    SELECT e.experiment, e.run_count,
           (SELECT COUNT(*) FROM runs r WHERE r.experiment = e.experiment AND r.status = 'done'),
           (SELECT COUNT(*) FROM runs r WHERE r.experiment = e.experiment AND r.status = 'failed'),
           printf('%.2f h', COALESCE((SELECT SUM(wall_s) FROM runs r WHERE r.experiment = e.experiment), 0) / 3600.0)
    FROM experiments e ORDER BY e.experiment" | sed 's/^/| /; s/$/ |/'
  echo
  echo "Per solver (done runs, their summed wall time):"
  echo
  echo "| experiment | solver | runs | compute |"
  echo "|---|---|---:|---:|"
  sqlite3 -readonly -separator ' | ' "$snapshot" "
    SELECT experiment, solver, COUNT(*), printf('%.2f h', SUM(wall_s) / 3600.0) FROM runs
    WHERE status = 'done' GROUP BY experiment, solver ORDER BY experiment, solver" |
    sed 's/^/| /; s/$/ |/'
  echo
  echo "By the day the cells finished (UTC; a study run in pieces may span machines, and PROVENANCE's"
  echo "commands say which ran where):"
  echo
  echo "| day | experiment | runs | compute |"
  echo "|---|---|---:|---:|"
  sqlite3 -readonly -separator ' | ' "$snapshot" "
    SELECT substr(finished_at, 1, 10), experiment, COUNT(*), printf('%.2f h', SUM(wall_s) / 3600.0)
    FROM runs WHERE status = 'done' GROUP BY 1, 2 ORDER BY 1, 2" | sed 's/^/| /; s/$/ |/'
} > "$out/PROVENANCE.md.new"
mv "$out/PROVENANCE.md.new" "$out/PROVENANCE.md"
echo "export-results: wrote $out: $kept"
