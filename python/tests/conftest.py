"""Fixtures of the kneewalk module's tests: the CLI they compare against, and the repository root.

CTest sets PYTHONPATH to build/python and KNEEWALK_CLI to the kneewalk binary; run by hand from the
repository root, `PYTHONPATH=build/python /usr/bin/python3 -m pytest python/tests` finds both.
"""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Runs `kneewalk ARGS...`; returns its stdout (fails the test on a non-zero exit)."""
    exe = os.environ.get("KNEEWALK_CLI", str(ROOT / "build/bin/kneewalk"))
    if not os.access(exe, os.X_OK):
        pytest.fail(f"the kneewalk CLI is not built at {exe} (set KNEEWALK_CLI)")

    def run(*args, check=True):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            pytest.fail(f"kneewalk {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
        return p

    run.exe = exe
    run.json = lambda *args: json.loads(run(*args).stdout)
    return run
