"""What the script-style Python tests share (tests/notebooks, tests/scripts): a check that prints
`ok`/`FAIL` and records the failure, and a command run that echoes the command line. A test's exit
status is 1 when `failures` is not empty."""
import subprocess

failures = []


def check(condition: bool, what: str) -> None:
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def run(cmd, **kw) -> subprocess.CompletedProcess:
    print("$ " + " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
