"""Shared fixtures of the fmpy conformance tests."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_path() -> str:
    """The packed FMU (built by `cargo xtask pack`, which the test script runs first)."""
    path = Path(os.environ.get("SEAT_FMU", ROOT / "dist" / "SeatHarvester.fmu"))
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo xtask pack` first")
    return str(path)


_skipped = []


def pytest_runtest_logreport(report):
    """Remembers every skipped test: a test that does not run checks nothing."""
    if report.skipped:
        _skipped.append(report.nodeid)


def pytest_sessionfinish(session, exitstatus):
    """Fails the run when a test was skipped, unless SEAT_ALLOW_SKIPS=1."""
    if _skipped and os.environ.get("SEAT_ALLOW_SKIPS") != "1" and exitstatus == 0:
        names = ", ".join(_skipped)
        print(f"\n{len(_skipped)} test(s) skipped, which counts as a failure here: {names}")
        session.exitstatus = 1
