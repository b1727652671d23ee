#!/usr/bin/env bash
# `ssmc` links no LibTorch and hands deep-RL work to `ssmc-drl` beside it (docs/experiments.md,
# "Two programs"): checked on the built programs.
set -euo pipefail
ssmc="$1"
drl="$(dirname "$ssmc")/ssmc-drl"
fail() { echo "FAIL: $*" >&2; exit 1; }
libs="$(ldd "$ssmc")"
drl_libs="$(ldd "$drl")"
if grep -q libtorch <<< "$libs"; then fail "$ssmc links LibTorch"; fi
grep -q libtorch <<< "$drl_libs" || fail "$drl does not link LibTorch"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# `train --help` is answered by ssmc-drl, under the name it was called by.
"$ssmc" train --help > "$work/help.txt"
grep -q "Usage: $ssmc train" "$work/help.txt" || fail "train --help: $(head -2 "$work/help.txt")"
# A study with a learner cell runs through ssmc (handed over), one without stays in ssmc.
cat > "$work/study.toml" <<'TOML'
name = "two_programs"
seeds = [1]
[budget]
episodes = 2
evaluation_every = 2
evaluation_episodes = 1
validation_episodes = 0
[[solver]]
kind = "policy"
name = "greedy"
[[solver]]
kind = "drl"
name = "sac"
TOML
strace_available=0
command -v strace > /dev/null && strace_available=1
if [ "$strace_available" = 1 ]; then
  strace -f -e trace=execve -o "$work/trace" "$ssmc" sweep "$work/study.toml" --db "$work/a.db" > /dev/null
  grep -q 'execve(".*ssmc-drl"' "$work/trace" || fail "the sweep with a learner was not handed to ssmc-drl"
  strace -f -e trace=execve -o "$work/trace2" "$ssmc" report --db "$work/a.db" --out "$work/report" > /dev/null
  if grep -q 'execve(".*ssmc-drl"' "$work/trace2"; then fail "report was handed to ssmc-drl"; fi
else
  "$ssmc" sweep "$work/study.toml" --db "$work/a.db" > /dev/null
  "$ssmc" report --db "$work/a.db" --out "$work/report" > /dev/null
fi
grep -q "sac" "$work/report/two_programs/summary.csv" || fail "the learner cell is not in the report"
echo "two programs: ok"
