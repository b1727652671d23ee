#!/usr/bin/env bash
# Input the readers cannot mean, refused with one line naming the field, the value and the rule,
# and exit code 2 (docs/reliability.md, "What the readers refuse").
set -u
ssmc="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/checks.sh"
# /dev/zero and pipes once hung the reader: no check may wait longer.
expect_error_timeout_s=20

# A path that is no readable regular file was read as an empty scenario (the defaults: "ok"), and
# /dev/zero for 1 GiB before it was refused.
expect_error "scenario check of a directory" "$work.* is a directory" -- "$ssmc" scenario check "$work"
expect_error "scenario check of /proc/self/mem" "/proc/self/mem: cannot read the scenario file" -- "$ssmc" scenario check /proc/self/mem
start=$(date +%s)
expect_error "scenario check of /dev/zero" "/dev/zero: cannot read the scenario file: it is not a regular file" -- "$ssmc" scenario check /dev/zero
check "/dev/zero is refused at once" test $(( $(date +%s) - start )) -le 2
mkfifo "$work/pipe.toml"
expect_error "scenario check of a pipe" "pipe.toml: cannot read the scenario file: it is not a regular file" -- "$ssmc" scenario check "$work/pipe.toml"
head -c 4194305 /dev/zero | tr '\0' '#' > "$work/big.toml"
expect_error "scenario file over 4 MiB" "big.toml: cannot read the scenario file: it is larger than the limit of 4194304 bytes" -- "$ssmc" scenario check "$work/big.toml"
expect_error "simulate --scenario of a directory" "is a directory" -- "$ssmc" simulate --scenario "$work" --out "$work/sim"
check "simulate of a directory: nothing written" test ! -e "$work/sim"
printf 'name = "dot"\nscenario_file = "."\nseeds = [1]\n[[solver]]\nkind = "policy"\nname = "hover"\n' > "$work/dot.toml"
expect_error "study scenario_file of a directory" "/\.: cannot read the scenario file: it is a directory" -- "$ssmc" sweep "$work/dot.toml" --db "$work/dot.db"
check "study scenario_file of a directory: no database made" test ! -e "$work/dot.db"

# Two equal cells were an internal error, exit 1, naming a hash ("two cells of tiny share the key
# 9b95..."); the axis and the value are named instead, before any database is made.
printf 'name = "tiny"\nseeds = [1]\n[grid]\n"time.slot_count" = [3, 3]\n[[solver]]\nkind = "policy"\nname = "hover"\n' > "$work/tiny.toml"
expect_error "a grid value given twice" "tiny.toml: grid.time.slot_count: 3 is given twice; the values of a grid axis must be distinct" -- "$ssmc" sweep "$work/tiny.toml" --db "$work/tiny.db"
check "a grid value given twice: no database made" test ! -e "$work/tiny.db"
printf 'name = "tiny"\nseeds = [1]\n[grid]\ntime.slot_count = [3, 4]\n"time.slot_count" = [5]\n[[solver]]\nkind = "policy"\nname = "hover"\n' > "$work/axis.toml"
expect_error "a grid axis given twice" "grid.time.slot_count: the axis is given twice" -- "$ssmc" sweep "$work/axis.toml" --db "$work/axis.db"
printf 'name = "tiny"\nseeds = [1]\n[[solver]]\nkind = "policy"\nname = "greedy"\n[solver.grid]\nviolation_probability = [0.1, 0.1]\n' > "$work/solver.toml"
expect_error "a solver grid value given twice" "solver\[0\].grid.violation_probability: 0.1 is given twice" -- "$ssmc" sweep "$work/solver.toml" --db "$work/solver.db"

# A finite reference far from the points gave a hypervolume of inf, printed with exit 0.
printf '1 2\n2 1\n' > "$work/points.txt"
expect_error "hypervolume overflow" "the hypervolume overflows a double" -- "$ssmc" pareto hv "$work/points.txt" --ref 3,1.797e308
check "a huge but finite hypervolume is still given" test "$("$ssmc" pareto hv "$work/points.txt" --ref 3,1e300)" = "2e+300"

# Grid keys are set by key, typed, never spliced into TOML text: this key once set slot_count = 3
# and commented the value out; a non-finite grid value is named as not finite.
printf 'name = "tiny"\nseeds = [1]\n[grid]\n"time.slot_count = 3\\n#" = [1]\n[[solver]]\nkind = "policy"\nname = "hover"\n' > "$work/splice.toml"
expect_error "a grid key with TOML in it" '"time.slot_count = 3\\n#": unknown key; known keys of \[time\]' -- "$ssmc" sweep "$work/splice.toml" --db "$work/splice.db"
for value in nan inf -inf; do
  printf 'name = "tiny"\nseeds = [1]\n[grid]\nradio.noise_dbm = [%s]\n[[solver]]\nkind = "policy"\nname = "hover"\n' "$value" > "$work/nonfinite.toml"
  expect_error "a grid value $value" "(grid radio.noise_dbm = $value): radio.noise_dbm = $value: must be a finite number" -- "$ssmc" sweep "$work/nonfinite.toml" --db "$work/nonfinite.db"
done

echo "$pass checks passed, $failures failed"
[ "$failures" -eq 0 ]
