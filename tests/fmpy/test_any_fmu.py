"""`harness simulate` on FMUs other than ours, against fmpy: the two C test FMUs of
`tests/fmus/` (Dahlquist and Oscillator, built here with gcc). Neither marks an output for
rating, so the harness only simulates; its CSV must hold fmpy's trace exactly."""

import math
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT
from test_fmi3 import assert_same_trace
from test_harness_matches_fmpy import harness_bin, read_csv  # noqa: F401  (fixture)

FMUS = ROOT / "tests" / "fmus"


def build(tmp_path: Path, name: str, source: str) -> Path:
    """Compiles tests/fmus/<source>/<source>.c and packs <name>.fmu (an FMI 3.0 one, whose
    source folder ends in 3, in its platform folder x86_64-linux)."""
    folder = FMUS / source
    platform = "x86_64-linux" if source.endswith("3") else "linux64"
    library = tmp_path / "binaries" / platform / f"{name}.so"
    library.parent.mkdir(parents=True)
    subprocess.run(
        ["gcc", "-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o", str(library),
         str(folder / f"{source}.c"), "-lm"],
        check=True,
    )
    fmu = tmp_path / f"{name}.fmu"
    with zipfile.ZipFile(fmu, "w") as archive:
        archive.write(folder / "modelDescription.xml", "modelDescription.xml")
        archive.write(library, f"binaries/{platform}/{name}.so")
    return fmu


@pytest.mark.parametrize(
    "name, source, stop, step",
    [("Oscillator", "oscillator", 2.0, 0.01), ("Dahlquist", "dahlquist", 5.0, 0.1),
     ("Dahlquist3", "dahlquist3", 5.0, 0.1)],
)
def test_harness_simulates_another_fmu_as_fmpy_does(harness_bin, tmp_path, name, source, stop, step):
    fmu = build(tmp_path, name, source)
    out = tmp_path / "run.csv"
    completed = subprocess.run(
        [harness_bin, "simulate", str(fmu), "--stop", str(stop), "--step", str(step), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert completed.returncode == 0, completed.stderr
    assert "ISO 2631-1" not in completed.stdout, "nothing was asked to be rated"
    header, data = read_csv(out)
    reference = simulate_fmu(str(fmu), fmi_type="CoSimulation", output_interval=step, stop_time=stop)
    assert_same_trace(header, data, reference)


@pytest.mark.parametrize(
    "start_values",
    [{}, {"k": 2.5, "x0": -3.0, "euler_substeps": 4}, {"negate": True, "percent": 37}],
    ids=["defaults", "euler", "negated-and-scaled"],
)
def test_harness_simulates_our_fmi3_test_fmu_with_no_options_as_fmpy_does(harness_bin, tmp_path, start_values):
    """The FMI 3.0 Dahlquist: its default experiment, Float64, Float32, Int32, UInt8 and
    Boolean variables, set and recorded as fmpy sets and records them."""
    fmu = build(tmp_path, "Dahlquist3", "dahlquist3")
    out = tmp_path / "run.csv"
    settings = []
    for name, value in start_values.items():
        settings += ["--set", f"{name}={str(value).lower()}"]
    completed = subprocess.run([harness_bin, "simulate", str(fmu), "--out", str(out), *settings],
                               capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr
    header, data = read_csv(out)
    # The description's stepSize, 0.1 s over 1 s, is also fmpy's default grid here.
    reference = simulate_fmu(str(fmu), fmi_type="CoSimulation", start_values=start_values)
    assert header == ["time", "x", "der_x", "step_count", "x_single"]
    assert len(reference) == 11
    assert_same_trace(header, data, reference)
    assert np.ptp(data[:, 1]) > 0


def test_an_fmi3_fmu_that_ends_the_simulation_ends_the_harness_run_there(harness_bin, tmp_path):
    fmu = build(tmp_path, "Dahlquist3", "dahlquist3")
    out = tmp_path / "run.csv"
    completed = subprocess.run(
        [harness_bin, "simulate", str(fmu), "--set", "stop_after=0.55", "--out", str(out), "--json"],
        capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr
    assert '"terminated_at": 0.55' in completed.stdout.replace("0.55000000000000004", "0.55"), completed.stdout
    header, data = read_csv(out)
    # The last row is where the model ended, with its state there (fmpy records FMI 3.0's at
    # the step's planned end instead, 0.6, with the same state: not compared here).
    assert data[-1, 0] == 0.55
    assert data[-1, header.index("x")] == pytest.approx(math.exp(-0.55), rel=1e-12)
    assert data[-2, 0] == pytest.approx(0.5, abs=1e-12)
