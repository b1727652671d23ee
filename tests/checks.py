"""What the script-style Python tests share (tests/notebooks, tests/scripts): a check that prints
`ok`/`FAIL` and records the failure, and a command run that echoes the command line. A test's exit
status is 1 when `failures` is not empty. Both run the notebooks and scripts with the ssmc Python
module of the build under test (python_module)."""
import os
import pathlib
import subprocess
import sys

failures = []


def check(condition: bool, what: str) -> None:
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def run(cmd, **kw) -> subprocess.CompletedProcess:
    print("$ " + " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)


def python_module(ssmc) -> pathlib.Path:
    """The python/ folder of the build tree that holds the program `ssmc` (the folder above it
    with a CMakeCache.txt): the ssmc Python module of the build under test, which the notebooks
    and scripts read the store with (SSMC_PYTHON for scripts/make-figures.sh and
    scripts/paper-claims.py). Also put first on this process's sys.path."""
    build = next((p for p in pathlib.Path(ssmc).resolve().parents
                  if (p / "CMakeCache.txt").is_file()), None)
    module = (build or pathlib.Path(ssmc).resolve().parent) / "python"
    if not list(module.glob("ssmc/_core*.so")):
        raise SystemExit(f"no ssmc Python module in {module} (ssmc/_core*.so): build the target "
                         "ssmc_python of the build under test first")
    if str(module) not in sys.path:
        sys.path.insert(0, str(module))
    return module


def with_module(ssmc) -> dict:
    """os.environ with SSMC_PYTHON set to python_module(ssmc)."""
    return {**os.environ, "SSMC_PYTHON": str(python_module(ssmc))}
