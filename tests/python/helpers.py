"""What the Python tests share: the ssmc program of the build, a scratch folder, the sources."""
import os
import pathlib
import subprocess
import tempfile

SOURCE_DIR = pathlib.Path(os.environ.get("SSMC_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
PROGRAM = os.environ.get("SSMC_PROGRAM", "")


def work_dir(name: str) -> pathlib.Path:
    """A fresh folder for one test case (under SSMC_TEST_WORK, else the system's temp dir)."""
    base = os.environ.get("SSMC_TEST_WORK") or tempfile.gettempdir()
    path = pathlib.Path(tempfile.mkdtemp(prefix=name + "-", dir=_ensure(base)))
    return path


def _ensure(path: str) -> str:
    os.makedirs(path, exist_ok=True)
    return path


def run_ssmc(*args: str) -> subprocess.CompletedProcess:
    """`ssmc ARGS...`; raises with its stderr when it fails."""
    if not PROGRAM:
        raise RuntimeError("SSMC_PROGRAM is not set (CTest sets it to the build's ssmc program)")
    done = subprocess.run([PROGRAM, *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"ssmc {' '.join(args)} exited {done.returncode}: {done.stderr}")
    return done
