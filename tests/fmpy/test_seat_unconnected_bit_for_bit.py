"""The seat FMU with nothing connected to its damper input gives the results it gave before
the input existed, bit for bit: the digests below are SHA-256 of the traces (float64,
little-endian, in the order of OUTPUTS) that fmpy recorded from the FMU packed at commit
1e96283, the last one without c2_command.

The half-car's cases set `seat_axes = inertial`, the fore-aft axis those releases reported
(the default now adds gravity's component g·theta1 a tilted seat-pad accelerometer senses).
Class E at 3 m/s throws the tyres off the road 5 % of the time: since commit 5fd2df8 a tyre
above the road pushes with nothing (its old law pushed across a gap of (ct/kt)·|dy/dt|), so
that case's digest is the one fmpy recorded from the FMU of that commit; the cases in contact
keep the digests of 1e96283."""

import hashlib

import numpy as np
import pytest
from fmpy import simulate_fmu

OUTPUTS = [
    "seat_acceleration", "seat_acceleration_x", "seat_displacement", "seat_velocity",
    "seat_travel", "frame_displacement", "pitch_angle", "front_tyre_force", "rear_tyre_force",
]

CASES = {
    "table-II": ({}, "f6005e89435fff18be776c94b55ca6cdc697a9d3c15597d2a64c10e92270f0c2"),
    "paper-optimum": (
        {"m2": 40.05, "k2": 18726.12, "c2": 19940.5, "V": 2.48},
        "7a94d4df47ef202b9b8e0d468dc300c6d55676c816fabe03768a929c06de7aba",
    ),
    "half-car-C": (
        {"model": 2, "road_class": 3, "seat_axes": 2},
        "f1f7c1aed6d27268e28ac6890059f61727073c8cd66ebe3ffa910b54d5f60957",
    ),
    "half-car-E-3mps": (
        {"model": 2, "road_class": 5, "V": 3.0, "seat_axes": 2},
        "8708e3bf8ebe0631c272a43124ee4bceeccd9aac98c7641b2014835a4686722d",
    ),
}


@pytest.mark.parametrize("case", CASES)
def test_the_unconnected_seat_gives_the_earlier_traces_bit_for_bit(fmu_path, case):
    start_values, expected = CASES[case]
    result = simulate_fmu(fmu_path, start_time=0, stop_time=10, output_interval=0.002,
                          start_values=start_values, output=OUTPUTS)
    digest = hashlib.sha256()
    for name in OUTPUTS:
        digest.update(np.ascontiguousarray(result[name], dtype="<f8").tobytes())
    assert digest.hexdigest() == expected
