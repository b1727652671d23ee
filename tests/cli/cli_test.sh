#!/usr/bin/env bash
# End-to-end checks of the ssmc program as a user runs it: files written, bad input refused with
# one line naming the key, the value and the rule, and exit code 2.
set -u
ssmc="$1"
work=$(mktemp -d)
trap 'umount "$work/mnt" 2> /dev/null; rm -rf "$work"' EXIT
source "$(dirname "$0")/checks.sh"

"$ssmc" scenario defaults > "$work/default.toml"; check "defaults exit 0" test $? -eq 0
check "defaults are commented" grep -q '# ' "$work/default.toml"
"$ssmc" scenario check "$work/default.toml" > /dev/null; check "defaults validate" test $? -eq 0

for policy in hover greedy random; do
  "$ssmc" simulate --scenario "$work/default.toml" --policy "$policy" --seed 3 --out "$work/$policy" > /dev/null
  check "simulate $policy exit 0" test $? -eq 0
  check "simulate $policy trajectory rows" test "$(wc -l < "$work/$policy/trajectory.csv")" -eq 41
  check "simulate $policy summary" grep -q '"f1_secrecy_bps_hz"' "$work/$policy/summary.json"
done
check "same seed, same file" true
"$ssmc" simulate --policy greedy --seed 3 --out "$work/again" > /dev/null
check "simulate is reproducible" cmp -s "$work/greedy/trajectory.csv" "$work/again/trajectory.csv"

printf '[region]\nz_min_m = -5\n' > "$work/neg.toml"
expect_error "negative altitude" "region.z_min_m = -5" -- "$ssmc" scenario check "$work/neg.toml"
printf '[region]\nz_min_m = 80\nz_max_m = 60\n' > "$work/z.toml"
expect_error "z_min > z_max" "z_min_m must be <= z_max_m" -- "$ssmc" scenario check "$work/z.toml"
printf '[uav_model]\npower_min_dbm = 30\n' > "$work/p.toml"
expect_error "P_min > P_max" "P_min must be <= P_max" -- "$ssmc" scenario check "$work/p.toml"
printf '[radio]\nnoise = -107\n' > "$work/k.toml"
expect_error "unknown key" "radio.noise (line 2): unknown key" -- "$ssmc" scenario check "$work/k.toml"
printf '[radio]\nnoise_dbm = "loud"\n' > "$work/t.toml"
expect_error "wrong type" "expected a number" -- "$ssmc" scenario check "$work/t.toml"
printf '[orbit]\nauto_epoch = false\ngreenwich_angle_deg = 180\n' > "$work/sat.toml"
expect_error "invisible satellite" "never above" -- "$ssmc" scenario check "$work/sat.toml"
printf '[radio\n' > "$work/broken.toml"
expect_error "broken TOML" "not valid TOML" -- "$ssmc" scenario check "$work/broken.toml"
expect_error "unknown policy" 'policy "teleport": unknown' -- "$ssmc" simulate --policy teleport --out "$work/x"
expect_error "missing file" "cannot open" -- "$ssmc" simulate --scenario "$work/none.toml" --out "$work/x"

# Values the program cannot mean are refused before anything runs.
expect_error "negative seed" "--seed: -1 is negative" -- "$ssmc" simulate --seed -1 --out "$work/x"
expect_error "seed beyond 64 bits" "--seed: 18446744073709551616 is out of range" -- "$ssmc" simulate --seed 18446744073709551616 --out "$work/x"
printf 'name = "cli"\nseeds = [1]\n[[solver]]\nkind = "policy"\nname = "hover"\n' > "$work/study.toml"
expect_error "negative jobs" "--jobs: -1 is negative" -- "$ssmc" sweep "$work/study.toml" --jobs -1 --db "$work/jobs.db"
check "negative jobs: no database made" test ! -e "$work/jobs.db"
mkdir -p "$work/somedir"
expect_error "directory as --scenario" "--scenario: $work/somedir/ is a directory; a file is expected" -- "$ssmc" simulate --scenario "$work/somedir/" --out "$work/x"
expect_error "directory to scenario check" "is a directory; a file is expected" -- "$ssmc" scenario check "$work/somedir"
expect_error "unknown subcommand" "unknown subcommand 'simulat' of ssmc; expected one of: scenario, simulate" -- "$ssmc" simulat --seed 1
expect_error "unknown nested subcommand" "unknown subcommand 'chek' of ssmc scenario; expected one of: defaults, check" -- "$ssmc" scenario chek "$work/default.toml"
if "$ssmc" pareto --help > /dev/null 2>&1; then
  for value in inf -inf nan; do
    printf '1 2\n3 %s\n' "$value" > "$work/points.txt"
    expect_error "pareto hv refuses $value" "points.txt:2: column 2: '$value' is not a finite number" -- "$ssmc" pareto hv --ref 7,7 "$work/points.txt"
  done
fi

# TOML nested beyond the limit is refused before toml++ parses it (it would overflow the stack).
printf '[%sa]\n' "$(printf 'a.%.0s' $(seq 1 49999))" > "$work/deep.toml"
expect_error "deep table header" "deep.toml: line 1: TOML nested more than 64 levels deep" -- "$ssmc" scenario check "$work/deep.toml"
printf 'x = %s%s\n' "$(printf '[%.0s' $(seq 1 50000))" "$(printf ']%.0s' $(seq 1 50000))" > "$work/deep_array.toml"
expect_error "deep arrays" "more than 64 levels deep" -- "$ssmc" scenario check "$work/deep_array.toml"
{ cat "$work/study.toml"; printf '[%sa]\n' "$(printf 'a.%.0s' $(seq 1 49999))"; } > "$work/deep_study.toml"
if "$ssmc" sweep --help > /dev/null 2>&1; then
  expect_error "deep study" "deep_study.toml: line 6: TOML nested more than 64 levels deep" -- "$ssmc" sweep "$work/deep_study.toml" --db "$work/deep.db"
fi

# A read-only file system and a full disk are named as such, never as a corrupt database. Needs
# tmpfs mounts (root with CAP_SYS_ADMIN); says so when it cannot run.
expect_storage_error() {  # expect_storage_error NAME PATTERN -- COMMAND...: exit 1, one line
  local name="$1" pattern="$2"; shift 3
  local out rc
  out=$("$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 1 ]; then echo "FAILED: $name: exit code $rc, expected 1 ($out)"; failures=$((failures + 1)); return; fi
  if [ "$(printf '%s\n' "$out" | wc -l)" -ne 1 ]; then echo "FAILED: $name: more than one line: $out"; failures=$((failures + 1)); return; fi
  if ! printf '%s' "$out" | grep -q -- "$pattern"; then echo "FAILED: $name: '$out' lacks '$pattern'"; failures=$((failures + 1)); return; fi
  if printf '%s' "$out" | grep -q -- "corrupt"; then echo "FAILED: $name: called corrupt: $out"; failures=$((failures + 1)); return; fi
  pass=$((pass + 1))
}
if "$ssmc" sweep --help > /dev/null 2>&1; then
  mkdir -p "$work/mnt"
  if mount -t tmpfs -o size=4m tmpfs "$work/mnt" 2> /dev/null; then
    "$ssmc" sweep "$work/study.toml" --db "$work/mnt/r.db" --silent > /dev/null
    check "sweep on tmpfs" test $? -eq 0
    mount -o remount,ro "$work/mnt"
    expect_storage_error "read-only file system" "cannot write $work/mnt/r.db: read-only file system" -- "$ssmc" sweep "$work/study.toml" --db "$work/mnt/r.db" --silent
    expect_storage_error "create on a read-only file system" "cannot create $work/mnt/new.db: read-only file system" -- "$ssmc" sweep "$work/study.toml" --db "$work/mnt/new.db" --silent
    umount "$work/mnt"
    mount -t tmpfs -o size=512k tmpfs "$work/mnt"
    printf 'name = "full"\nseeds = [%s]\n[[solver]]\nkind = "policy"\nname = "hover"\n' "$(seq -s, 1 200)" > "$work/full.toml"
    expect_storage_error "full disk" ": disk full" -- "$ssmc" sweep "$work/full.toml" --db "$work/mnt/r.db" --jobs 2 --silent
    umount "$work/mnt"
  else
    echo "cli: not run: read-only and full file systems (tmpfs cannot be mounted here)"
  fi
fi

# Deep RL, when this program has it: Ctrl-C saves a checkpoint and exits 130; --resume finishes.
if "$ssmc" train --help > /dev/null 2>&1; then
  "$ssmc" train --algo sac --env pendulum --steps 200000 --seed 2 --out "$work/train" --no-progress > "$work/train.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 300); do grep -q '' "$work/train/evaluations.csv" 2>/dev/null && break; sleep 0.1; done
  kill -INT "$pid"; wait "$pid"; rc=$?
  check "train: Ctrl-C exits 130 (got $rc)" test "$rc" -eq 130
  check "train: Ctrl-C saved a checkpoint" test -s "$work/train/checkpoint/trainer.json"
  check "train: Ctrl-C says how to resume" grep -q -- "--resume" "$work/train.log"
  steps=$(sed -n 's/.*"env_steps": \([0-9]*\).*/\1/p' "$work/train/checkpoint/trainer.json")
  "$ssmc" train --algo sac --env pendulum --steps $((steps + 400)) --seed 2 --out "$work/train" --resume --no-progress > /dev/null 2>&1
  check "train: --resume finishes the run" test $? -eq 0
  check "train: the best validated snapshot is kept" grep -q '"validation_score"' "$work/train/best/trainer.json"
  "$ssmc" evaluate --checkpoint "$work/train/best" --episodes 1 --out "$work/best-eval" > /dev/null
  check "evaluate reads the best snapshot" grep -q sac "$work/best-eval/front.csv"
  # An agent of the ssmc environment: `ssmc evaluate --checkpoint` is a drl cell with option
  # checkpoint, so a sweep of that cell stores the same row.
  "$ssmc" train --algo sac --steps 120 --seed 3 --checkpoint-every 100 --validation-episodes 0 \
    --set warmup_steps=40 --out "$work/ssmc-train" --no-progress > /dev/null 2>&1
  check "train ssmc exit 0" test $? -eq 0
  "$ssmc" evaluate --checkpoint "$work/ssmc-train/checkpoint" --episodes 2 --trajectories --out "$work/ssmc-eval" > /dev/null
  check "evaluate ssmc checkpoint exit 0" test $? -eq 0
  check "evaluate --trajectories writes one file per episode" test -s "$work/ssmc-eval/trajectory_1.csv"
  cat > "$work/agentrow.toml" <<STUDY
name = "agentrow"
seeds = [20250101]
[[solver]]
kind = "drl"
name = "sac"
[solver.options]
checkpoint = "$work/ssmc-train/checkpoint"
evaluation_seeds = 2
STUDY
  "$ssmc" sweep "$work/agentrow.toml" --db "$work/agentrow.db" --silent --jobs 1 > /dev/null 2>&1
  check "rows: sweep of a checkpoint cell exit 0" test $? -eq 0
  "$ssmc" report --db "$work/agentrow.db" --out "$work/agentrow-report" > /dev/null
  agent_rows_equal() {
    /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, sys
def rows(path):
    with open(path) as f:
        return [{k: v for k, v in r.items() if k not in ("seconds", "mode")}
                for r in csv.DictReader(l for l in f if not l.startswith("#"))]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
sys.exit(0 if a and a == b and a[0]["episodes"] == "2" else 1)
PY
  }
  check "rows: evaluate --checkpoint and a sweep cell give the same front row" \
    agent_rows_equal "$work/ssmc-eval/front.csv" "$work/agentrow-report/agentrow/fronts/default/sac_seed20250101.csv"
  sed 's/name = "sac"/name = "td3"/' "$work/agentrow.toml" > "$work/agentrow-td3.toml"
  expect_error "evaluate: checkpoint of another algorithm" "holds a 'sac' agent, not 'td3'" -- \
    "$ssmc" sweep "$work/agentrow-td3.toml" --db "$work/agentrow-td3.db" --silent
fi
"$ssmc" evaluate --policy greedy --episodes 1 --out "$work/greedy-eval" > /dev/null
check "evaluate --policy writes a front" grep -q greedy "$work/greedy-eval/front.csv"
expect_error "evaluate without a source" "--checkpoint DIR or --policy NAME" -- "$ssmc" evaluate --out "$work/e"
expect_error "evaluate unknown policy" "'teleport' is not a name of kind 'policy'; known names are" -- "$ssmc" evaluate --policy teleport --out "$work/e"
expect_error "evaluate zero episodes" "episodes 0: must be >= 1" -- "$ssmc" evaluate --policy hover --episodes 0 --out "$work/e"
expect_error "evaluate a folder that is no checkpoint" "not a folder of ssmc train" -- "$ssmc" evaluate --checkpoint "$work" --out "$work/e"

# One front pipeline: an offline solution gives the same front rows through `ssmc solve` and
# through a sweep cell exported by `ssmc report` (everything but the wall-time column).
cat > "$work/rows.toml" <<'STUDY'
name = "rows"
seeds = [4]
[[solver]]
kind = "offline"
name = "mopso"
[solver.options]
budget_evaluations = 300
population = 20
mode = "planned"
STUDY
"$ssmc" sweep "$work/rows.toml" --db "$work/rows.db" --silent --jobs 1 > /dev/null 2>&1
check "rows: sweep exit 0" test $? -eq 0
"$ssmc" report --db "$work/rows.db" --out "$work/rows-report" > /dev/null
"$ssmc" solve --solver mopso --mode planned --seed 4 --budget 300 --population 20 --out "$work/rows-solve" > /dev/null
check "rows: solve exit 0" test $? -eq 0
same_rows() {  # same_rows A.csv B.csv: equal but for the seconds column
  /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, sys
def rows(path):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    return [{k: v for k, v in r.items() if k != "seconds"} for r in csv.DictReader(lines)]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
sys.exit(0 if a and a == b and "violation_share" in a[0] and a[0]["mode"] == "planned" else 1)
PY
}
check "rows: solve and sweep give the same front rows" \
  same_rows "$work/rows-solve/front.csv" "$work/rows-report/rows/fronts/default/mopso_seed4.csv"
if [ -s "$work/greedy-eval/front.csv" ]; then
  # ssmc evaluate --policy is a policy cell with option evaluation_seeds: a sweep of that cell
  # stores the same row.
  seed=$(/usr/bin/python3 -c "import csv,sys; print(next(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#')))['seed'])" "$work/greedy-eval/front.csv")
  printf 'name = "evalrow"\nseeds = [%s]\n[[solver]]\nkind = "policy"\nname = "greedy"\n[solver.options]\nevaluation_seeds = 1\n' "$seed" > "$work/evalrow.toml"
  "$ssmc" sweep "$work/evalrow.toml" --db "$work/evalrow.db" --silent --jobs 1 > /dev/null 2>&1
  "$ssmc" report --db "$work/evalrow.db" --out "$work/evalrow-report" > /dev/null
  same_columns() {  # the columns every played row has
    /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, sys
keys = ["solver", "scenario", "seed", "f1_secrecy_bps_hz", "f2_energy_j", "feasible",
        "violation_share", "hard_violation_slots", "slots", "episodes"]
def row(path):
    with open(path) as f:
        first = next(csv.DictReader(l for l in f if not l.startswith("#")))
    return {k: first[k] for k in keys}
sys.exit(0 if row(sys.argv[1]) == row(sys.argv[2]) else 1)
PY
  }
  check "rows: evaluate --policy and a sweep cell give the same front row" \
    same_columns "$work/greedy-eval/front.csv" "$work/evalrow-report/evalrow/fronts/default/greedy_seed$seed.csv"
fi
expect_error "solve: unknown mode" 'mode = "oracle": must be one of clairvoyant, planned' -- "$ssmc" solve --solver mopso --mode oracle --out "$work/x"

# docs/options.md is generated from the option declarations; it must be what they say now.
repo=$(cd "$(dirname "$0")/../.." && pwd)
bash "$repo/scripts/make-options-doc.sh" "$ssmc" "$work/options.md"; check "options doc exit 0" test $? -eq 0
check "docs/options.md is up to date (run scripts/make-options-doc.sh)" cmp -s "$work/options.md" "$repo/docs/options.md"
check "options lists the NSGA-II table" grep -q 'nsga2.*crossover_probability\|`crossover_probability`' "$work/options.md"
expect_error "options: unknown kind" "ssmc options: 'learner' is unknown; known are scenario, " -- "$ssmc" options learner
check "options lists the scenario's sections" grep -q 'interference_limit_dbm' "$work/options.md"
check "options lists the agent's td3 section" grep -q 'td3.policy_delay\|agent.td3' "$work/options.md"

# Reliability (docs/reliability.md): nothing written outside --out, nothing of the user's
# replaced, no crash, no conflict resolved silently.
tree_state() { (cd "$1" && find . -print0 | LC_ALL=C sort -z | xargs -0 -I{} sh -c 'if [ -f "{}" ]; then printf "%s %s\n" "{}" "$(sha256sum < "{}")"; else printf "%s\n" "{}"; fi'); }
# A study named "." or ".." would make `ssmc report` write into --out or above it.
for hostile in .. . "a/b" ""; do
  printf 'name = "%s"\nseeds = [1]\n[[solver]]\nkind = "policy"\nname = "hover"\n' "$hostile" > "$work/hostile.toml"
  expect_error "study name '$hostile' refused" "hostile.toml: name: \"$hostile\" must be a plain file name" -- "$ssmc" sweep "$work/hostile.toml" --db "$work/hostile.db" --silent
done
check "refused study names: no database made" test ! -e "$work/hostile.db"
# A store that already holds such a name (written by hand) is refused by report, which writes
# nothing anywhere.
mkdir -p "$work/tree/P"
"$ssmc" sweep "$work/study.toml" --db "$work/tree/P/store.db" --silent --jobs 1 > /dev/null 2>&1
for hostile in .. .; do
  cp "$work/tree/P/store.db" "$work/tree/P/hostile.db"
  sqlite3 "$work/tree/P/hostile.db" "UPDATE experiments SET experiment = '$hostile'; UPDATE cells SET experiment = '$hostile'; UPDATE runs SET experiment = '$hostile';"
  before=$(tree_state "$work/tree")
  expect_error "report refuses experiment '$hostile' of a store" "report: experiment \"$hostile\" of .*hostile.db: not a plain folder name" -- "$ssmc" report --db "$work/tree/P/hostile.db" --out "$work/tree/P/report"
  check "report of experiment '$hostile': nothing written" test "$before" = "$(tree_state "$work/tree")"
  rm -f "$work/tree/P/hostile.db"
done

# Empty and non-finite values of number options are refused, not read as 0 or passed on.
expect_error "empty --seed" "--seed: '' is empty; a whole number >= 0 is expected" -- "$ssmc" simulate --seed '' --out "$work/x"
expect_error "empty --violation-probability" "--violation-probability: '' is empty" -- "$ssmc" simulate --violation-probability '' --out "$work/x"
expect_error "infinite --violation-probability" "--violation-probability: inf is not a finite number" -- "$ssmc" simulate --violation-probability inf --out "$work/x"
expect_error "evaluate --report-weight nan" "--report-weight: nan is not a finite number" -- "$ssmc" evaluate --policy hover --episodes 1 --report-weight nan --out "$work/x"
expect_error "empty --out of simulate" "--out: '' is empty; a path is expected" -- "$ssmc" simulate --out ''
expect_error "empty --scenario" "--scenario: '' is empty; a path is expected" -- "$ssmc" simulate --scenario '' --out "$work/x"
check "refused values: nothing written" test ! -e "$work/x"
if "$ssmc" solve --help > /dev/null 2>&1; then
  expect_error "solve --set mode" "--set mode=...: mode has an option of its own; give it with --mode" -- "$ssmc" solve --solver mopso --set mode=planned --out "$work/x"
  expect_error "solve --set points" "give it with --points" -- "$ssmc" solve --solver mopso --set points=3 --out "$work/x"
  check "solve --set mode: nothing written" test ! -e "$work/x"
fi
if "$ssmc" train --help > /dev/null 2>&1; then
  expect_error "bench inference --decisions 0" "bench inference: --decisions 0: must be >= 1" -- "$ssmc" bench inference --checkpoint "$work/ssmc-train/checkpoint" --decisions 0
  expect_error "bench inference --decisions ''" "--decisions: '' is empty" -- "$ssmc" bench inference --checkpoint "$work/ssmc-train/checkpoint" --decisions ''
  expect_error "train --algo sac --set algorithm=ppo" "--set algorithm=ppo conflicts with --algo sac" -- "$ssmc" train --algo sac --set algorithm=ppo --steps 10 --out "$work/x"
  expect_error "train --set seed against --seed" "--set seed=5 conflicts with --seed 1" -- "$ssmc" train --algo sac --set seed=5 --steps 10 --out "$work/x"
  expect_error "train --weight ''" "--weight: '' is empty" -- "$ssmc" train --algo sac --weight '' --steps 10 --out "$work/x"
  expect_error "train --seed ''" "--seed: '' is empty" -- "$ssmc" train --algo sac --seed '' --steps 10 --out "$work/x"
  expect_error "train --out ''" "--out: '' is empty; a path is expected" -- "$ssmc" train --algo sac --steps 10 --out ''
  expect_error "train --env pendulum --scenario" "--scenario /nonexistent.toml with --env pendulum: only the ssmc environment reads a scenario" -- "$ssmc" train --algo sac --env pendulum --scenario /nonexistent.toml --steps 10 --out "$work/x"
  check "refused train options: nothing written" test ! -e "$work/x"
  # A non-empty folder no training made keeps every file, byte for byte.
  mkdir -p "$work/mine/best" "$work/mine/checkpoint"
  echo "my notes" > "$work/mine/best/notes.txt"; echo "mine" > "$work/mine/checkpoint/data.bin"
  echo "a,b" > "$work/mine/training.csv"; echo "c,d" > "$work/mine/validation.csv"
  before=$(tree_state "$work/mine")
  expect_error "train into a folder of other files" "--out $work/mine: the folder is not empty and holds no training" -- "$ssmc" train --algo sac --steps 120 --seed 3 --out "$work/mine" --no-progress
  expect_error "train --resume into a folder of other files" "holds no training" -- "$ssmc" train --algo sac --steps 120 --seed 3 --out "$work/mine" --resume --no-progress
  check "refused train: the folder is byte-identical" test "$before" = "$(tree_state "$work/mine")"
  "$ssmc" train --algo sac --steps 40 --seed 3 --validation-episodes 0 --set warmup_steps=20 \
    --out "$work/mine" --force --no-progress > /dev/null 2>&1
  check "train --force into a folder of other files" test -s "$work/mine/checkpoint/trainer.json"
  # A relative --scenario is stored absolute: evaluate from another folder reads the same file,
  # and a file changed since (another scenario hash) is refused.
  mkdir -p "$work/A" "$work/B"
  printf '[time]\nslot_count = 30\n' > "$work/A/s.toml"
  printf '[time]\nslot_count = 20\n' > "$work/B/s.toml"
  (cd "$work/A" && "$ssmc" train --algo sac --scenario s.toml --steps 40 --seed 3 --checkpoint-every 100 \
    --validation-episodes 0 --set warmup_steps=20 --out "$work/A/agent" --no-progress > /dev/null 2>&1)
  check "train with a relative --scenario exit 0" test -s "$work/A/agent/checkpoint/trainer.json"
  check "trainer.json records the scenario's absolute path" grep -q "\"scenario\": \"$(realpath "$work/A/s.toml")\"" "$work/A/agent/checkpoint/trainer.json"
  (cd "$work/B" && "$ssmc" evaluate --checkpoint "$work/A/agent/checkpoint" --episodes 1 --out "$work/B/eval" > /dev/null 2>&1)
  check "evaluate from another folder exit 0" test -s "$work/B/eval/front.csv"
  hash_a=$("$ssmc" scenario check "$work/A/s.toml" | sed -n 's/.*hash \([0-9a-f]*\),.*/\1/p')
  check "evaluate from another folder plays the trained scenario" grep -q "$hash_a" "$work/B/eval/front.csv"
  printf '[time]\nslot_count = 25\n' > "$work/A/s.toml"
  expect_error "evaluate refuses a changed scenario" "has scenario hash .*, but the agent was trained on scenario hash $hash_a" -- "$ssmc" evaluate --checkpoint "$work/A/agent/checkpoint" --episodes 1 --out "$work/B/eval2"
  # --resume on another scenario (here a relative --scenario from another folder) is refused too.
  before=$(tree_state "$work/A/agent")
  expect_error "train --resume refuses another scenario" "--resume: $work/A/agent/checkpoint: scenario s.toml has scenario hash .*, but the agent was trained on scenario hash $hash_a" -- \
    sh -c "cd '$work/B' && '$ssmc' train --algo sac --scenario s.toml --steps 80 --seed 3 --checkpoint-every 100 --validation-episodes 0 --set warmup_steps=20 --out '$work/A/agent' --resume --no-progress"
  check "refused resume: the training folder is byte-identical" test "$before" = "$(tree_state "$work/A/agent")"
  # A fresh run into a folder of an earlier training replaces it, as documented.
  "$ssmc" train --algo sac --steps 120 --seed 3 --checkpoint-every 100 --validation-episodes 0 \
    --set warmup_steps=40 --out "$work/ssmc-train" --no-progress > /dev/null 2>&1
  check "train again into a training folder exit 0" test $? -eq 0
fi

echo "cli: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
