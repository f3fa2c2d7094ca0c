"""The harness's SSP master (`harness cosim`) against libcosim's on the same system: the
semi-active seat of examples/semi-active.ssp. Both masters step the FMUs by the Jacobi
scheme from the same initialisation (see harness-core's cosim::master and the runner's
documentation), so the traces must agree bit for bit; the times differ only by libcosim's
integer nanoseconds."""

import csv
import os
import re
import subprocess
from pathlib import Path

import pytest

import libcosim_runner
from conftest import ROOT

HARNESS = Path(os.environ.get("HARNESS_BIN", ROOT / "target" / "release" / "harness"))
SYSTEM = ROOT / "examples" / "semi-active.ssp"
SIGNALS = [
    "seat.seat_acceleration",
    "seat.seat_velocity",
    "seat.seat_mount_velocity",
    "seat.c2_command",
    "controller.c2_command",
    "controller.seat_velocity",
]


@pytest.fixture(scope="module")
def harness_bin():
    if not HARNESS.is_file():
        pytest.fail(f"{HARNESS} does not exist: build it with `cargo build --release -p harness`")
    if not SYSTEM.is_file():
        pytest.fail(f"{SYSTEM} does not exist: run `cargo xtask pack` first")
    return str(HARNESS)


def harness_traces(harness_bin, folder, stop, settings):
    out = folder / "harness.csv"
    arguments = [harness_bin, "cosim", str(SYSTEM), "--stop", str(stop), "--out", str(out),
                 "--record", ",".join(SIGNALS)]
    for name, value in settings.items():
        arguments += ["--set", f"controller.{name}={value}"]
    subprocess.run(arguments, check=True, capture_output=True)
    with open(out, newline="") as handle:
        rows = list(csv.reader(handle))
    return {name: [float(row[index]) for row in rows[1:]] for index, name in enumerate(rows[0])}


def libcosim_traces(folder, stop, settings):
    variant = libcosim_runner.integer_variant(SYSTEM, folder / "variant")
    parameters = variant / "controller.ssv"
    text = parameters.read_text()
    for name, value in settings.items():
        element = "Integer" if name in ("law", "switching") else "Real"
        replaced = re.sub(
            rf'(<ssv:Parameter name="{name}"><ssv:{element} value=")[^"]*"', rf'\g<1>{value}"', text
        )
        if replaced == text:
            text = text.replace(
                "</ssv:Parameters>",
                f'<ssv:Parameter name="{name}"><ssv:{element} value="{value}"/></ssv:Parameter></ssv:Parameters>',
            )
        else:
            text = replaced
    parameters.write_text(text)
    return libcosim_runner.run(variant, SIGNALS, 0.002, stop)


@pytest.mark.parametrize(
    "settings, stop",
    [
        ({}, 10.0),
        ({"switching": 1}, 2.0),
        ({"law": 2, "groundhook_gain": 3000}, 2.0),
        ({"law": 3, "hybrid_ratio": 0.7}, 2.0),
    ],
    ids=["skyhook-continuous", "skyhook-on-off", "groundhook", "hybrid"],
)
def test_the_traces_equal_libcosims_bit_for_bit(harness_bin, tmp_path, settings, stop):
    ours = harness_traces(harness_bin, tmp_path, stop, settings)
    theirs = libcosim_traces(tmp_path, stop, settings)
    count = round(stop / 0.002) + 1
    assert len(ours["time"]) == len(theirs["time"]) == count
    assert max(abs(a - b) for a, b in zip(ours["time"], theirs["time"])) <= 1e-12
    for signal in SIGNALS:
        differing = [k for k, (a, b) in enumerate(zip(ours[signal], theirs[signal])) if a != b]
        assert not differing, f"{signal} differs at {len(differing)} points, first at row {differing[0]}"
    # Not a trivial agreement: the command moves, and in both masters the seat's input at
    # row k is the controller's output at row k - 1 (Jacobi: one step later).
    command = ours["controller.c2_command"]
    assert max(command) > 2 * min(command) > 0
    for trace in (ours, theirs):
        assert trace["seat.c2_command"][1:] == trace["controller.c2_command"][:-1]
        assert trace["controller.seat_velocity"][1:] == trace["seat.seat_velocity"][:-1]
