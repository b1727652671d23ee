#!/usr/bin/env bash
# Executes every study notebook (notebooks/*.ipynb) headless against a result database and writes
#   OUTDIR/figures/*.png, *.pdf   the figures (docs/notebooks.md lists them)
#   OUTDIR/html/<study>.html      each executed notebook
#   OUTDIR/index.html             the HTML report: every notebook, its run time, its figures
#   OUTDIR/timings.tsv            notebook, seconds, status
# Usage: scripts/make-figures.sh DB OUTDIR [NOTEBOOK ...]   (default: every notebook)
# A study missing from DB is not a failure: its notebook says how to produce it and draws nothing.
# SSMC_READING=alice_cancels draws the paper variant's runs under the second reading of the jamming
# at Alice (default: printed; docs/reproduction.md).
# The notebooks read the store through the ssmc Python module (target ssmc_python): that of the
# build folder SSMC_PYTHON names (its python/ folder), by default build/release/python.
# Exit status 1 when a notebook failed to execute, 2 on wrong usage.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 DB OUTDIR [NOTEBOOK ...]" >&2
  exit 2
fi
here="$(cd "$(dirname "$0")/.." && pwd)"
db="$(realpath -m "$1")"
out="$(realpath -m "$2")"
shift 2
if [ ! -f "$db" ]; then
  echo "make-figures: $db: no such result database (create one with: ssmc sweep experiments/studies/comparison.toml --quick --db $db)" >&2
  exit 2
fi
module="$(realpath -m "${SSMC_PYTHON:-$here/build/release/python}")"
if ! compgen -G "$module/ssmc/_core*.so" > /dev/null; then
  echo "make-figures: no ssmc Python module in $module (ssmc/_core*.so); build it with: cmake --build --preset release --target ssmc_python (or set SSMC_PYTHON to another build's python folder)" >&2
  exit 2
fi
export PYTHONPATH="$module${PYTHONPATH:+:$PYTHONPATH}"
if [ $# -gt 0 ]; then notebooks=("$@"); else notebooks=("$here"/notebooks/*.ipynb); fi
# An export's compressed database (scripts/export-results.sh): read from a decompressed copy.
unpacked=""
if [[ "$db" == *.xz ]]; then
  unpacked="$(mktemp -d)"
  xz -dc "$db" > "$unpacked/$(basename "${db%.xz}")"
  db="$unpacked/$(basename "${db%.xz}")"
fi

# Debian's interpreter, whatever python3 is first on PATH (a pyenv lacks the packages); its own
# kernelspec in a private JUPYTER_PATH so the notebooks run on /usr/bin/python3 and nothing else.
python=/usr/bin/python3
kernels="$(mktemp -d)"
trap 'rm -rf "$kernels" ${unpacked:+"$unpacked"}' EXIT
"$python" -m ipykernel install --prefix "$kernels" --name python3 > /dev/null 2>&1
export JUPYTER_PATH="$kernels/share/jupyter"
export SSMC_DB="$db" SSMC_FIGURES="$out/figures" MPLBACKEND="module://matplotlib_inline.backend_inline"
export PYDEVD_DISABLE_FILE_VALIDATION=1  # silences ipykernel's debugger note about frozen modules
mkdir -p "$out/figures" "$out/html"

failed=0
printf 'notebook\tseconds\tstatus\n' > "$out/timings.tsv"
total_start=$(date +%s.%N)
for nb in "${notebooks[@]}"; do
  name="$(basename "$nb" .ipynb)"
  start=$(date +%s.%N)
  status=ok
  if ! "$python" -m nbconvert --to html --execute --ExecutePreprocessor.timeout=1200 \
      --ExecutePreprocessor.kernel_name=python3 --output-dir "$out/html" --output "$name" \
      "$nb" > "$out/html/$name.log" 2>&1; then
    status=failed
    failed=1
    echo "make-figures: $name failed; see $out/html/$name.log" >&2
    tail -20 "$out/html/$name.log" >&2
  fi
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  printf '%s\t%.1f\t%s\n' "$name" "$seconds" "$status" >> "$out/timings.tsv"
  printf 'make-figures: %-26s %6.1f s  %s\n' "$name" "$seconds" "$status"
done
total=$(echo "$(date +%s.%N) - $total_start" | bc)
printf 'make-figures: %d notebooks in %.1f s; figures in %s\n' "${#notebooks[@]}" "$total" "$out/figures"

"$python" - "$out" "$db" <<'EOF'
import html, pathlib, sys, datetime
out, db = pathlib.Path(sys.argv[1]), sys.argv[2]
rows = [line.split("\t") for line in (out / "timings.tsv").read_text().splitlines()[1:]]
parts = [f"<!doctype html><meta charset='utf-8'><title>ssmc figures</title>",
         "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}img{max-width:48%;"
         "margin:4px;border:1px solid #ddd}td,th{padding:2px 10px;text-align:left}</style>",
         f"<h1>ssmc figures</h1><p>From <code>{html.escape(db)}</code>, "
         f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC.</p>",
         "<table><tr><th>notebook</th><th>seconds</th><th>status</th></tr>"]
parts += [f"<tr><td><a href='html/{n}.html'>{n}</a></td><td>{s}</td><td>{st}</td></tr>"
          for n, s, st in rows]
parts.append("</table>")
for n, _, _ in rows:
    figures = sorted(out.glob("figures/*.png"))
    log = out / "html" / f"{n}.html"
    own = [f for f in figures if log.exists() and f"{f.stem}.png" in log.read_text(errors="ignore")]
    parts.append(f"<h2><a href='html/{n}.html'>{n}</a></h2>")
    parts += [f"<a href='figures/{f.name}'><img src='figures/{f.name}' alt='{f.stem}'></a>"
              f" <a href='figures/{f.stem}.pdf'>pdf</a>" for f in own]
    if not own:
        parts.append("<p>No figures (see the notebook for why).</p>")
tmp = out / "index.html.tmp"
tmp.write_text("\n".join(parts))
tmp.replace(out / "index.html")
EOF
echo "make-figures: report $out/index.html"
exit $failed
