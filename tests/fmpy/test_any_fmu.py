"""`harness simulate` on FMUs other than ours, against fmpy: the two C test FMUs of
`tests/fmus/` (Dahlquist and Oscillator, built here with gcc). Neither marks an output for
rating, so the harness only simulates; its CSV must hold fmpy's trace exactly."""

import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT
from test_harness_matches_fmpy import harness_bin, read_csv  # noqa: F401  (fixture)

FMUS = ROOT / "tests" / "fmus"


def build(tmp_path: Path, name: str, source: str) -> Path:
    """Compiles tests/fmus/<source>/<source>.c and packs <name>.fmu."""
    folder = FMUS / source
    library = tmp_path / "binaries" / "linux64" / f"{name}.so"
    library.parent.mkdir(parents=True)
    subprocess.run(
        ["gcc", "-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o", str(library),
         str(folder / f"{source}.c"), "-lm"],
        check=True,
    )
    fmu = tmp_path / f"{name}.fmu"
    with zipfile.ZipFile(fmu, "w") as archive:
        archive.write(folder / "modelDescription.xml", "modelDescription.xml")
        archive.write(library, f"binaries/linux64/{name}.so")
    return fmu


@pytest.mark.parametrize(
    "name, source, stop, step",
    [("Oscillator", "oscillator", 2.0, 0.01), ("Dahlquist", "dahlquist", 5.0, 0.1)],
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
    assert header == list(reference.dtype.names)
    assert data.shape[0] == len(reference)
    for column, variable in enumerate(header):
        assert np.array_equal(data[:, column], reference[variable].astype(float)), variable
