"""The harness's master against fmpy's on the same FMU: the CSV traces are equal, bit for bit
(the CSV writes the shortest decimal that reads back as the same double)."""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT

HARNESS = Path(os.environ.get("HARNESS_BIN", ROOT / "target" / "release" / "harness"))


@pytest.fixture(scope="module")
def harness_bin():
    if not HARNESS.is_file():
        pytest.fail(f"{HARNESS} does not exist: build it with `cargo build --release -p harness`")
    return str(HARNESS)


def read_csv(path):
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    header = rows[0]
    data = np.array([[float(value) for value in row] for row in rows[1:]])
    return header, data


@pytest.mark.parametrize(
    "settings",
    [[], ["k2=5000"], ["m2=40.05", "k2=18726.12", "c2=19940.5", "V=2.48"], ["model=3", "road_class=5"]],
    ids=["table-2", "soft-seat", "paper-optimum", "full-vehicle"],
)
def test_harness_trace_equals_fmpy(fmu_path, harness_bin, tmp_path, settings):
    out = tmp_path / "harness.csv"
    arguments = [harness_bin, "simulate", fmu_path, "--stop", "10", "--step", "0.002", "--out", str(out)]
    for setting in settings:
        arguments += ["--set", setting]
    subprocess.run(arguments, check=True, capture_output=True)
    header, data = read_csv(out)
    start_values = {name: float(value) for name, value in (setting.split("=") for setting in settings)}
    reference = simulate_fmu(fmu_path, fmi_type="CoSimulation", output_interval=0.002, stop_time=10, start_values=start_values)
    assert header[0] == "time"
    assert list(header[1:]) == [name for name in reference.dtype.names if name != "time"]
    assert data.shape[0] == len(reference)
    for column, name in enumerate(header):
        differing = np.flatnonzero(data[:, column] != reference[name])
        assert differing.size == 0, f"{name}: {differing.size} values differ, the first at row {differing[:1]}"
