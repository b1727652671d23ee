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
# Both programs list every subcommand, in the same order.
subcommands() { "$1" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }'; }
expected="scenario simulate pareto bound train bench solve evaluate sweep options report"
[ "$(subcommands "$ssmc" | xargs)" = "$expected" ] || fail "ssmc --help lists: $(subcommands "$ssmc" | xargs)"
[ "$(subcommands "$drl" | xargs)" = "$expected" ] || fail "ssmc-drl --help lists: $(subcommands "$drl" | xargs)"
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
  # Decided per command line: a study without learners, and the options of a kind ssmc has, stay.
  sed '/kind = "drl"/,$d' "$work/study.toml" | sed '$d' > "$work/no_learner.toml"
  strace -f -e trace=execve -o "$work/trace3" "$ssmc" sweep "$work/no_learner.toml" --db "$work/b.db" > /dev/null
  if grep -q 'execve(".*ssmc-drl"' "$work/trace3"; then fail "a sweep without learners was handed to ssmc-drl"; fi
  strace -f -e trace=execve -o "$work/trace4" "$ssmc" options policy > /dev/null
  if grep -q 'execve(".*ssmc-drl"' "$work/trace4"; then fail "options policy was handed to ssmc-drl"; fi
  strace -f -e trace=execve -o "$work/trace5" "$ssmc" options drl > "$work/options_drl.md"
  grep -q 'execve(".*ssmc-drl"' "$work/trace5" || fail "options drl was not handed to ssmc-drl"
  grep -q 'warmup_steps' "$work/options_drl.md" || fail "options drl lacks the agent's table"
  # A checkpoint of `ssmc train` (handed over) judged by `ssmc evaluate --checkpoint` (handed over).
  strace -f -e trace=execve -o "$work/trace6" "$ssmc" train --algo sac --steps 120 --seed 3 \
    --checkpoint-every 100 --validation-episodes 0 --set warmup_steps=40 --out "$work/agent" \
    --no-progress > /dev/null
  grep -q 'execve(".*ssmc-drl"' "$work/trace6" || fail "train was not handed to ssmc-drl"
  strace -f -e trace=execve -o "$work/trace7" "$ssmc" evaluate --checkpoint "$work/agent/checkpoint" \
    --episodes 1 --out "$work/eval" > /dev/null
  grep -q 'execve(".*ssmc-drl"' "$work/trace7" || fail "evaluate --checkpoint was not handed to ssmc-drl"
  grep -q sac "$work/eval/front.csv" || fail "evaluate --checkpoint wrote no front"
else
  "$ssmc" sweep "$work/study.toml" --db "$work/a.db" > /dev/null
  "$ssmc" report --db "$work/a.db" --out "$work/report" > /dev/null
fi
grep -q "sac" "$work/report/two_programs/summary.csv" || fail "the learner cell is not in the report"
echo "two programs: ok"
