"""The packed SeatController FMU checked by fmpy: its model description validates, it runs
in co-simulation with input signals, its command follows the laws as written here from the
papers, and bad values are refused with a message."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import ROOT

CONTROLLER = str(ROOT / "dist" / "SeatController.fmu")


def law(seat, mount, law, switching, sky=2000.0, ground=2000.0, ratio=0.5, low=100.0, high=20000.0):
    """The command, written from the papers independently of the FMU's code."""
    relative = seat - mount
    sky_applies = seat * relative > 0
    ground_applies = -mount * relative > 0
    if switching == 1:
        wanted_sky, wanted_ground = high, high
    else:
        wanted_sky = sky * seat / relative if relative else 0.0
        wanted_ground = -ground * mount / relative if relative else 0.0
    if law == 1:
        wanted = wanted_sky if sky_applies else None
    elif law == 2:
        wanted = wanted_ground if ground_applies else None
    else:
        wanted = (ratio * (wanted_sky if sky_applies else 0.0)
                  + (1 - ratio) * (wanted_ground if ground_applies else 0.0)
                  if sky_applies or ground_applies else None)
    return min(max(low if wanted is None else wanted, low), high)


def test_validate_fmu_finds_no_problems():
    assert validate_fmu(CONTROLLER) == []


def test_the_model_description_declares_the_inputs_output_and_feedthrough():
    description = read_model_description(CONTROLLER)
    causality = {variable.name: variable.causality for variable in description.modelVariables}
    assert causality["seat_velocity"] == causality["mount_velocity"] == "input"
    assert causality["c2_command"] == "output"
    command = next(unknown for unknown in description.outputs if unknown.variable.name == "c2_command")
    assert {variable.name for variable in command.dependencies} == {"seat_velocity", "mount_velocity"}


@pytest.mark.parametrize("law_number, switching", [(1, 1), (1, 2), (2, 1), (2, 2), (3, 1), (3, 2)])
def test_simulates_with_input_signals_and_follows_the_laws(law_number, switching):
    times = np.linspace(0.0, 2.0, 1001)
    signals = np.array(
        list(zip(times, 0.3 * np.sin(2 * np.pi * 1.3 * times), 0.2 * np.sin(2 * np.pi * 3.1 * times + 1.0))),
        dtype=[("time", np.float64), ("seat_velocity", np.float64), ("mount_velocity", np.float64)],
    )
    result = simulate_fmu(
        CONTROLLER, fmi_type="CoSimulation", stop_time=2.0, output_interval=0.002,
        start_values={"law": law_number, "switching": switching},
        input=signals, output=["seat_velocity", "mount_velocity", "c2_command"],
    )
    # fmpy sets the inputs at the start of each communication step and records the outputs at
    # its end: the row at t_k (k >= 1) carries the signals of t_(k-1), the first row those of
    # t_0. The expected command is computed from the signals supplied, never from the
    # FMU's own report of its inputs.
    in_effect = np.concatenate([signals[:1], signals[:-1]])
    expected = [law(seat, mount, law_number, switching)
                for seat, mount in zip(in_effect["seat_velocity"], in_effect["mount_velocity"])]
    assert np.array_equal(result["seat_velocity"], in_effect["seat_velocity"])
    assert np.array_equal(result["mount_velocity"], in_effect["mount_velocity"])
    # The law's arithmetic is the same few operations in the same order: equal, bit for bit.
    assert np.array_equal(result["c2_command"], expected)
    assert len(set(result["c2_command"])) > 1, "the command varies with the velocities"


def test_bad_start_value_is_an_error_with_a_message(capfd):
    with pytest.raises(FMICallException):
        simulate_fmu(CONTROLLER, fmi_type="CoSimulation", stop_time=1.0,
                     start_values={"hybrid_ratio": 1.5})
    logged = capfd.readouterr()
    assert "hybrid_ratio must lie in [0, 1]" in logged.out + logged.err
