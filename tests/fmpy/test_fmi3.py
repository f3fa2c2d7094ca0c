"""The FMI 3.0 archives of both FMUs (`dist/fmi3/`, packed by `cargo xtask pack` from the
same library as the FMI 2.0 ones) checked by fmpy: their model descriptions validate, fmpy's
FMI 3.0 runs give the FMI 2.0 runs' traces bit for bit, and `harness simulate` of an FMI 3.0
archive, with no options but where to write, writes fmpy's trace exactly."""

import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import ROOT
from test_harness_matches_fmpy import harness_bin, read_csv  # noqa: F401  (fixture)

DIST = ROOT / "dist"
NAMES = ["SeatHarvester", "SeatController"]


def archive(name, version):
    path = DIST / (f"fmi3/{name}.fmu" if version == 3 else f"{name}.fmu")
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo xtask pack` first")
    return str(path)


@pytest.mark.parametrize("name", NAMES)
def test_the_fmi3_archive_validates_clean(name):
    assert validate_fmu(archive(name, 3)) == []


@pytest.mark.parametrize("name", NAMES)
def test_the_fmi3_description_declares_what_the_fmi2_one_does(name):
    two = read_model_description(archive(name, 2))
    three = read_model_description(archive(name, 3))
    assert three.fmiVersion == "3.0"
    assert three.instantiationToken == two.guid
    assert three.coSimulation.modelIdentifier == two.coSimulation.modelIdentifier
    variables_two = {variable.name: variable for variable in two.modelVariables}
    variables_three = {variable.name: variable for variable in three.modelVariables}
    # FMI 3.0 adds the independent variable time, which 2.0's description of ours leaves out.
    assert set(variables_three) - set(variables_two) <= {"time"}
    assert set(variables_two) <= set(variables_three)
    for variable_name, variable in variables_two.items():
        other = variables_three[variable_name]
        assert (other.valueReference, other.causality, other.variability) == (
            variable.valueReference, variable.causality, variable.variability), variable_name
        assert other.unit == variable.unit, variable_name
        assert other.start == variable.start, variable_name
    assert [unknown.variable.name for unknown in three.outputs] == [
        unknown.variable.name for unknown in two.outputs]


SEAT_CASES = [
    {},
    {"k2": 5000.0},
    {"m2": 40.05, "k2": 18726.12, "c2": 19940.5, "V": 2.48},
    {"model": 2, "road_class": 3},
    {"model": 3, "road_class": 5},
]


@pytest.mark.parametrize("start_values", SEAT_CASES, ids=["table-2", "soft-seat", "paper-optimum", "half-car", "full-vehicle"])
def test_fmpy_gives_the_fmi2_trace_bit_for_bit_from_the_fmi3_seat(start_values):
    runs = [simulate_fmu(archive("SeatHarvester", version), fmi_type="CoSimulation", stop_time=10.0,
                         output_interval=0.002, start_values=start_values) for version in (2, 3)]
    two, three = runs
    assert two.dtype.names == three.dtype.names
    assert len(two) == len(three) == 5001
    for name in two.dtype.names:
        assert np.array_equal(two[name], three[name]), name
    assert np.ptp(three["seat_acceleration"]) > 0, "the seat moves"


@pytest.mark.parametrize("law_number", [1, 2, 3])
def test_fmpy_gives_the_fmi2_trace_bit_for_bit_from_the_fmi3_controller(law_number):
    times = np.linspace(0.0, 2.0, 1001)
    signals = np.array(
        list(zip(times, 0.3 * np.sin(2 * np.pi * 1.3 * times), 0.2 * np.sin(2 * np.pi * 3.1 * times + 1.0))),
        dtype=[("time", np.float64), ("seat_velocity", np.float64), ("mount_velocity", np.float64)],
    )
    runs = [simulate_fmu(archive("SeatController", version), fmi_type="CoSimulation", stop_time=2.0,
                         output_interval=0.002, start_values={"law": law_number}, input=signals,
                         output=["seat_velocity", "mount_velocity", "c2_command"]) for version in (2, 3)]
    two, three = runs
    for name in two.dtype.names:
        assert np.array_equal(two[name], three[name]), name
    assert len(set(three["c2_command"])) > 1, "the command varies with the velocities"


@pytest.mark.parametrize("name", NAMES)
def test_harness_simulates_the_fmi3_archive_with_no_options_as_fmpy_does(harness_bin, tmp_path, name):
    """No setting, no times: the description's default experiment. fmpy is given the same
    output interval, the description's stepSize (by default it coarsens the grid until it
    has at most 1000 intervals); --out only names where the trace goes."""
    fmu = archive(name, 3)
    out = tmp_path / "run.csv"
    completed = subprocess.run([harness_bin, "simulate", fmu, "--out", str(out)], capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr
    header, data = read_csv(out)
    experiment = read_model_description(fmu).defaultExperiment
    reference = simulate_fmu(fmu, fmi_type="CoSimulation", output_interval=float(experiment.stepSize))
    assert_same_trace(header, data, reference)


def assert_same_trace(header, data, reference):
    """The same columns (the harness writes them in the description's order, fmpy groups
    them by type) with the same values, bit for bit."""
    assert header[0] == "time"
    assert sorted(header) == sorted(reference.dtype.names)
    assert data.shape[0] == len(reference)
    for column, variable in enumerate(header):
        assert np.array_equal(data[:, column], reference[variable].astype(float)), variable


@pytest.mark.parametrize("name", NAMES)
def test_harness_info_says_the_version(harness_bin, name):
    completed = subprocess.run([harness_bin, "info", archive(name, 3)], capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr
    assert "FMI version" in completed.stdout and "3.0" in completed.stdout
    assert "Instantiation token" in completed.stdout
    assert "x86_64-linux" in completed.stdout
