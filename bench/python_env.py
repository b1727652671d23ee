#!/usr/bin/env python3
"""Speed of the Python module (docs/python.md, "Speed"): module import time, ssmc.Env.step per
second from Python, ssmc.VectorEnv steps per second (n = 64), and the C++ environment's own steps
per second in the same process (a C++ loop with uniform random actions, resets included), so the
Python overhead is measured on the same build and machine. Each rate is given in wall time and in
the process's CPU time, which a loaded machine inflates less. Not a test.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_env.py [--steps 20000]
"""
import argparse
import os
import subprocess
import sys
import time


def import_time() -> float:
    """Seconds to `import ssmc` in a fresh interpreter (median of 5)."""
    code = "import time; t = time.perf_counter(); import ssmc; print(time.perf_counter() - t)"
    times = sorted(float(subprocess.run([sys.executable, "-c", code], capture_output=True,
                                        text=True, check=True, env=os.environ).stdout)
                   for _ in range(5))
    return times[2]


def timed(run) -> tuple:
    """(wall, CPU) seconds of one call of `run`."""
    wall, cpu = time.perf_counter(), time.process_time()
    run()
    return time.perf_counter() - wall, time.process_time() - cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=20000, help="steps per timing")
    parser.add_argument("--repeats", type=int, default=3, help="timings; the best is reported")
    args = parser.parse_args()
    steps = args.steps

    imported = import_time()
    import numpy as np
    import ssmc

    def cpp_loop() -> None:
        ssmc._core._bench_cpp_steps(None, steps, 1)

    rng = np.random.default_rng(1)
    actions = rng.uniform(-1.0, 1.0, size=(steps, 4))

    def python_loop(env):
        def run() -> None:
            env.reset(seed=1)
            step = env.step
            for k in range(steps):
                _, _, terminated, truncated, _ = step(actions[k])
                if terminated or truncated:
                    env.reset()
        return run

    python_env = python_loop(ssmc.Env())
    python_env_full = python_loop(ssmc.Env(full_info=True))

    n = 64
    batches = max(1, steps // n)
    vector_actions = rng.uniform(-1.0, 1.0, size=(batches, n, 4))

    vec = ssmc.VectorEnv(n)

    def vector_env() -> None:
        vec.reset(seed=1)
        for k in range(batches):
            vec.step(vector_actions[k])

    # Interleaved, so that a change of the machine's load falls on all three alike.
    timings = {"cpp": [], "py": [], "full": [], "vec": []}
    for _ in range(args.repeats):
        timings["cpp"].append(timed(cpp_loop))
        timings["py"].append(timed(python_env))
        timings["full"].append(timed(python_env_full))
        timings["vec"].append(timed(vector_env))
    best = {k: (min(w for w, _ in v), min(c for _, c in v)) for k, v in timings.items()}
    print(f"import ssmc: {imported * 1e3:.1f} ms (wall, median of 5)")
    print(f"{'':30}{'wall':>24}{'CPU time':>24}")
    counts = {"cpp": steps, "py": steps, "full": steps, "vec": batches * n}
    names = {"cpp": "C++ loop (same process)", "py": "ssmc.Env.step from Python",
             "full": "  the same, full_info=True", "vec": f"ssmc.VectorEnv n={n}, 1 core"}
    for k in ("cpp", "py", "full", "vec"):
        cells = [f"{counts[k] / t:9.0f} steps/s {t / counts[k] * 1e6:6.2f} us" for t in best[k]]
        print(f"{names[k]:30}{cells[0]:>24}{cells[1]:>24}")
    for i, what in enumerate(("wall", "CPU time")):
        cpp_us = best["cpp"][i] / steps * 1e6
        py_us = best["py"][i] / steps * 1e6
        full_us = best["full"][i] / steps * 1e6
        vec_share = (counts["vec"] / best["vec"][i]) / (steps / best["cpp"][i])
        print(f"{what}: Env.step is {py_us - cpp_us:+.2f} us over the C++ step "
              f"({full_us - cpp_us:+.2f} us with full_info); VectorEnv at {vec_share:.2f} of the "
              f"C++ rate")
    print(f"load: {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f} "
          f"on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
