"""The packed FMU checked by a second, independent tool: fmpy validates its model
description and simulates it in co-simulation mode."""

import csv
import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import ROOT

# The paper's GA optimum (Fig. 5) and its reported RMS seat acceleration.
PAPER_OPTIMUM = {"m2": 40.05, "k2": 18726.12, "c2": 19940.50, "V": 2.48}
PAPER_OPTIMUM_RMS = 0.2726


def simulate(fmu_path, interval=0.002, stop=10.0, output=None, **start_values):
    return simulate_fmu(
        fmu_path,
        fmi_type="CoSimulation",
        output_interval=interval,
        stop_time=stop,
        start_values=start_values,
        output=output,
    )


def test_validate_fmu_finds_no_problems(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description_declares_the_paper_variables(fmu_path):
    description = read_model_description(fmu_path)
    variables = {variable.name: variable for variable in description.modelVariables}
    for name in ["m1", "I1", "k1", "c1", "l1", "l2", "m2", "k2", "c2", "V", "As", "Ar", "lambda", "tau", "dt", "seed"]:
        assert variables[name].causality == "parameter", name
    assert variables["seat_acceleration"].causality == "output"
    assert variables["seat_acceleration"].unit == "m/s2"
    assert variables["k2"].variability == "tunable"
    assert variables["m2"].variability == "fixed"
    assert description.coSimulation.canGetAndSetFMUstate
    assert description.coSimulation.canSerializeFMUstate


def stored_study_table():
    """The study table the Rust tests hold the harness's runs to (tests/reference)."""
    with open(ROOT / "tests" / "reference" / "paper-study-table.csv", newline="") as handle:
        rows = csv.DictReader(line for line in handle if not line.startswith("#"))
        return {row["case"]: row for row in rows}


@pytest.mark.parametrize(
    "case, start_values",
    [("Table II baseline", {}), ("k2 = 5000 N/m", {"k2": 5000.0}), ("paper's optimum", PAPER_OPTIMUM)],
)
def test_simulates_in_co_simulation_as_the_rust_reference_does(fmu_path, case, start_values):
    result = simulate(fmu_path, **start_values)
    assert len(result) == 5001
    assert result["time"][0] == 0.0 and math.isclose(result["time"][-1], 10.0)
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name
    assert result["seat_acceleration"][0] == 0.0  # from rest
    stored = stored_study_table()[case]
    # The largest displacement and the last pitch are values of the trace, recorded from the
    # harness's run of this FMU: equal, bit for bit. The r.m.s. sums in another order than
    # Rust's (numpy sums pairwise): within 1e-14.
    assert np.max(np.abs(result["seat_displacement"])) == float(stored["peak_seat_displacement_m"])
    assert result["pitch_angle"][-1] == float(stored["pitch_at_10_s_rad"])
    rms = math.sqrt(np.mean(result["seat_acceleration"] ** 2))
    assert rms == pytest.approx(float(stored["rms_m_s2"]), rel=1e-14, abs=0), rms


def test_softer_seat_spring_changes_the_response(fmu_path):
    default = simulate(fmu_path)["seat_displacement"]
    soft = simulate(fmu_path, k2=5000.0)["seat_displacement"]
    assert np.max(np.abs(soft)) > np.max(np.abs(default))


def test_communication_steps_do_not_change_the_seat_trace(fmu_path):
    reference = simulate(fmu_path, interval=0.002)
    lookup = {round(t / 0.002): a for t, a in zip(reference["time"], reference["seat_acceleration"])}
    for interval in [0.01, 0.0013]:
        result = simulate(fmu_path, interval=interval)
        shared = 0
        for t, a in zip(result["time"], result["seat_acceleration"]):
            index = round(t / 0.002)
            if math.isclose(t, index * 0.002, rel_tol=0, abs_tol=1e-9):
                expected = lookup[index]
                assert a == expected, (interval, t)  # bit for bit, as the README claims
                shared += 1
        assert shared >= 10.0 / (0.026 if interval == 0.0013 else interval) - 1, (interval, shared)


def test_paper_optimum_gives_the_published_rms(fmu_path):
    result = simulate(fmu_path, **PAPER_OPTIMUM)
    acceleration = result["seat_acceleration"]
    assert len(acceleration) == 5001
    rms = math.sqrt(np.mean(acceleration**2))
    # The README claims 0.11 % from the published value; allowed 0.2 %.
    assert rms == pytest.approx(PAPER_OPTIMUM_RMS, rel=0.002), rms


def test_bad_start_value_is_an_error_with_a_message(fmu_path, capfd):
    with pytest.raises(FMICallException, match="fmi2SetReal failed"):
        simulate(fmu_path, m2=-1.0, stop=1.0)
    logged = capfd.readouterr()
    assert "invalid value -1 for m2" in logged.out + logged.err


@pytest.mark.parametrize("road_class", [1, 3, 8], ids=["A", "C", "H"])
def test_half_car_simulates_in_fmpy(fmu_path, road_class):
    result = simulate(fmu_path, model=2, road_class=road_class)
    assert len(result) == 5001
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name
    # The pitch follows the road: bounded by a few times the road's own slope over the
    # wheelbase (1.5 m), unlike the paper's drifting pitch.
    road_slope = np.max(np.abs(result["front_road_height"] - result["rear_road_height"])) / 1.5
    assert 0.0 < np.max(np.abs(result["pitch_angle"])) < 5.0 * road_slope
    assert np.max(np.abs(result["seat_travel"])) > 0.0
    # Static deflections are constant calculated parameters: the seat carries m2 g / k2.
    static = simulate(fmu_path, stop=0.01, output=["seat_static_deflection"], model=2, road_class=road_class)
    assert np.all(static["seat_static_deflection"] == pytest.approx(80 * 9.80665 / 10000, rel=1e-12))


def test_half_car_rougher_roads_shake_more(fmu_path):
    runs = [simulate(fmu_path, model=2, road_class=c) for c in (2, 4, 6)]
    rms = [math.sqrt(np.mean(run["seat_acceleration"] ** 2)) for run in runs]
    lost = [max(run["front_contact_loss_fraction"][-1], run["rear_contact_loss_fraction"][-1]) for run in runs]
    # Each class step doubles the road's amplitude, and while the tyres keep contact the
    # model is linear.
    assert lost[0] == 0 and lost[1] == 0
    assert rms[1] / rms[0] == pytest.approx(4.0, rel=1e-6)
    # On class F the tyres leave the road at times: no longer linear, still rougher.
    assert lost[2] > 0
    assert rms[2] / rms[1] != pytest.approx(4.0, rel=1e-6)
    assert rms[2] > 3 * rms[1]


def test_model_description_declares_the_model_enumeration(fmu_path):
    description = read_model_description(fmu_path)
    variables = {variable.name: variable for variable in description.modelVariables}
    assert variables["model"].type == "Enumeration"
    items = {item.name: item.value for item in variables["model"].declaredType.items}
    assert {name: int(value) for name, value in items.items()} == {"paper": 1, "half_car": 2, "full_vehicle": 3}
    assert variables["model"].start in ("1", 1)


def test_full_vehicle_simulates_in_fmpy(fmu_path):
    """The full vehicle on a class E road: the frame rolls and the seat moves sideways; on a
    pivoting front axle (the default) both front tyres carry the same force, the rear ones
    not; with identical tracks nothing rolls."""
    result = simulate(fmu_path, model=3, road_class=5)
    assert len(result) == 5001
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name
    assert np.sqrt(np.mean(result["roll_angle"] ** 2)) > 1e-4
    assert np.sqrt(np.mean(result["seat_acceleration_y"] ** 2)) > 0.01
    assert np.array_equal(result["front_left_tyre_force"], result["front_right_tyre_force"])
    assert not np.array_equal(result["rear_left_tyre_force"], result["rear_right_tyre_force"])
    identical = simulate(fmu_path, model=3, road_class=5, tracks=2)
    assert np.all(identical["roll_angle"] == 0.0)
    assert np.all(identical["seat_acceleration_y"] == 0.0)
