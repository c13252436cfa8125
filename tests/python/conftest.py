"""Purpose: what the Python module's tests share: repository paths and the surecover
command run as a subprocess, to compare the module with it. CTest sets SURECOVER_SOURCE_DIR,
SURECOVER_BINARY and PYTHONPATH (build/python) for every suite (tests/python/CMakeLists.txt)."""
import dataclasses
import os
import pathlib
import subprocess

SOURCE_DIR = pathlib.Path(os.environ["SURECOVER_SOURCE_DIR"])
BINARY = os.environ["SURECOVER_BINARY"]


def repo_path(relative):
    """`relative` (e.g. "maps/maze.yaml") inside the source tree, as a string."""
    return str(SOURCE_DIR / relative)


@dataclasses.dataclass
class Outcome:
    exit_code: int
    out: str
    err: str


def run_command(*args):
    """build/surecover with `args`, to completion."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=300)
    return Outcome(done.returncode, done.stdout, done.stderr)


def command_error(*args):
    """The one-line message of a command that must refuse its input (exit 2), without the
    "surecover <command>: error: " prefix."""
    outcome = run_command(*args)
    assert outcome.exit_code == 2, outcome
    assert outcome.err.count("\n") == 1 and outcome.err.endswith("\n"), outcome.err
    prefix = f"surecover {args[0]}: error: "
    assert outcome.err.startswith(prefix), outcome.err
    return outcome.err[len(prefix):-1]
