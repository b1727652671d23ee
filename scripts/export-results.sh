#!/usr/bin/env bash
# Exports a result database into the repository's results/ folder, so that a reader can redraw every
# table and figure without running anything:
#   OUT/paper.db            a consistent snapshot of the database (SQLite's online backup, safe while
#                           a sweep is still writing), when it is at most SSMC_EXPORT_MAX_MB (20) MB
#   OUT/report/             `ssmc report` of every experiment in it: Markdown, CSV, JSON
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
trap 'rm -f "$snapshot"' EXIT
sqlite3 "$db" ".backup '$snapshot'"
size_mb=$(( $(stat -c %s "$snapshot") / 1048576 ))
rm -rf "$out/report.new"
"$ssmc" report --db "$snapshot" --out "$out/report.new" > /dev/null
rm -rf "$out/report"
mv "$out/report.new" "$out/report"
if [ "$size_mb" -le "$max_mb" ]; then
  mv "$snapshot" "$out/paper.db"
  kept="\`paper.db\` ($size_mb MB, a snapshot of the database)"
else
  rm -f "$out/paper.db"
  kept="no database copy ($size_mb MB is over SSMC_EXPORT_MAX_MB = $max_mb MB): the CSV of \`report/\` only"
fi

{
  echo "# Provenance of this export"
  echo
  echo "- exported: $(date -u +%Y-%m-%dT%H:%M:%SZ) from \`$db\` by \`scripts/export-results.sh\`"
  echo "- repository commit at export: \`$(git -C "$here" rev-parse HEAD)\`$(git -C "$here" diff --quiet HEAD -- . ':!results' || echo ' (with uncommitted changes)')"
  echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo "- kept: $kept, and \`report/\` (\`ssmc report\` of it)"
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
  sqlite3 -separator ' | ' "$db" "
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
  sqlite3 -separator ' | ' "$db" "
    SELECT experiment, solver, COUNT(*), printf('%.2f h', SUM(wall_s) / 3600.0) FROM runs
    WHERE status = 'done' GROUP BY experiment, solver ORDER BY experiment, solver" |
    sed 's/^/| /; s/$/ |/'
} > "$out/PROVENANCE.md.new"
mv "$out/PROVENANCE.md.new" "$out/PROVENANCE.md"
echo "export-results: wrote $out: $kept"
