#!/usr/bin/env python3
"""ssmc's SAC and TransSAC gradient steps against the same update in PyTorch, run in one go.

Alternates the C++ benchmark (ssmc_bench_drl, SacGradientStep/sac/32/4 and transsac/32/4) with its
PyTorch copy (sac_update_torch.py) for --rounds rounds, A, B, A, B, ..., each one thread, and
prints the medians of CPU time per step and the ratio PyTorch / ssmc. The sizes come from the
benchmark's own context, so both sides train the same networks on the same observation and action
sizes. Needs Debian's python3-torch (`apt install python3-torch`) for /usr/bin/python3.

Usage: bench/drl/compare_pytorch.py [--bench build/release/bench/drl/ssmc_bench_drl]
                                    [--rounds 5] [--seconds 1] [--json OUT]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ALGORITHMS = ("sac", "transsac")


def load():
    return os.getloadavg()[0]


def run_cpp(bench, seconds):
    out = subprocess.run(
        [bench, "--benchmark_filter=SacGradientStep/(sac|transsac)/32/4$",
         "--benchmark_format=json", f"--benchmark_min_time={seconds}"],
        check=True, capture_output=True, text=True).stdout
    report = json.loads(out)
    times = {}
    for b in report["benchmarks"]:
        algo = b["name"].split("/")[1]
        scale = {"ms": 1.0, "us": 1e-3, "ns": 1e-6}[b["time_unit"]]
        times[algo] = b["cpu_time"] * scale
    return report["context"], times


def run_torch(python, algo, sizes, seconds):
    out = subprocess.run(
        [python, os.path.join(HERE, "sac_update_torch.py"), "--algo", algo,
         "--observation", sizes["observation_size"], "--action", sizes["action_size"],
         "--rewards", sizes["reward_size"], "--seconds", str(seconds), "--repeats", "1"],
        check=True, capture_output=True, text=True).stdout
    return json.loads(out)["ms_per_step"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default="build/release/bench/drl/ssmc_bench_drl")
    parser.add_argument("--python", default="/usr/bin/python3", help="a Python with torch")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--json", help="write every measurement here")
    args = parser.parse_args()
    if not os.access(args.bench, os.X_OK):
        sys.exit(f"--bench {args.bench}: not an executable; build the ssmc_bench_drl target")
    env_check = subprocess.run([args.python, "-c", "import torch"], capture_output=True)
    if env_check.returncode != 0:
        sys.exit(f"--python {args.python}: cannot import torch (apt install python3-torch)")

    loads = [load()]
    cpp = {a: [] for a in ALGORITHMS}
    torch = {a: [] for a in ALGORITHMS}
    context = None
    for r in range(args.rounds):
        context, times = run_cpp(args.bench, args.seconds)
        for a in ALGORITHMS:
            cpp[a].append(times[a])
        for a in ALGORITHMS:
            torch[a].append(run_torch(args.python, a, context, args.seconds))
        loads.append(load())
        print(f"round {r + 1}/{args.rounds}: " + ", ".join(
            f"{a} ssmc {cpp[a][-1]:.2f} ms, PyTorch {torch[a][-1]:.2f} ms" for a in ALGORITHMS),
            file=sys.stderr)

    print(f"sizes: observation {context['observation_size']}, action {context['action_size']}, "
          f"objectives {context['reward_size']}; 2 x 128 hidden, batch 128, d_model 32, K 4; "
          f"one thread; {args.rounds} interleaved rounds; load average {min(loads):.2f}-{max(loads):.2f}")
    print("| gradient step | ssmc (C++) ms | PyTorch ms | PyTorch / ssmc |")
    print("|---|---:|---:|---:|")
    result = {"context": context, "loads": loads, "rounds": {}}
    for a in ALGORITHMS:
        c, t = statistics.median(cpp[a]), statistics.median(torch[a])
        ratios = [tt / cc for cc, tt in zip(cpp[a], torch[a])]
        print(f"| {a} | {c:.2f} (range {min(cpp[a]):.2f}-{max(cpp[a]):.2f}) | "
              f"{t:.2f} (range {min(torch[a]):.2f}-{max(torch[a]):.2f}) | "
              f"{t / c:.2f}x (per round {min(ratios):.2f}-{max(ratios):.2f}) |")
        result["rounds"][a] = {"ssmc_ms": cpp[a], "pytorch_ms": torch[a]}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
