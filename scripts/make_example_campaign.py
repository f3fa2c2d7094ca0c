#!/usr/bin/env python3
"""Writes the example field campaign of examples/campaign: a machine whose seat is not the
paper's (k2 = 14 000 N/m, c2 = 900 N.s/m, tyre contact length Lc = 0.35 m), simulated by the
seat-harvester FMU (the full vehicle) on ISO 8608 roads, recorded as the paper's sensors
would record it in steady motion (the first 5 s from rest left out): tri-axial accelerometers of 100 mV/g and +-40 m/s2 on the seat pad and on
the floor at the seat mounting, 0.003 m/s2 r.m.s. of broadband noise each, digitised with 16
bits over the range and sampled at 200 Hz. Three runs are for the fit (CAMPAIGN.toml), one
is held out (HELD_OUT.toml). The same seeds give the same files on every run.

Needs the harness (cargo build -p harness) and the packed FMU (cargo xtask pack).

    python3 scripts/make_example_campaign.py [folder] [harness]
"""
import os
import random
import subprocess
import sys
import tempfile

RATE = 200.0
SECONDS = 30.0
SETTLING = 5.0
RANGE = 40.0
NOISE = 0.003
LSB = 2.0 * RANGE / 65536.0
TRUTH = {"k2": 14000.0, "c2": 900.0, "Lc": 0.35}
# name, speed (km/h), road class, road seed, noise seed, held out
RUNS = [
    ("field C, 5 km/h", 5.0, "C", 9101, 51, False),
    ("field D, 4 km/h", 4.0, "D", 9102, 52, False),
    ("field D, 8 km/h", 8.0, "D", 9103, 53, False),
    ("field C, 7 km/h", 7.0, "C", 9104, 54, True),
]
CLASSES = "ABCDEFGH"
POINTS = {
    "seat": ["seat_acceleration_x", "seat_acceleration_y", "seat_acceleration"],
    "floor": ["floor_acceleration_x", "floor_acceleration_y", "floor_acceleration_z"],
}


def simulate(harness, speed, road_class, seed, path):
    settings = ["model=full_vehicle", f"V={speed / 3.6!r}", f"road_class={CLASSES.index(road_class) + 1}",
                f"seed={seed}", "dt=0.001"] + [f"{name}={value!r}" for name, value in TRUTH.items()]
    command = [harness, "simulate", "--stop", str(SECONDS + SETTLING), "--step", str(1.0 / RATE), "--out", path,
               "--record", ",".join(POINTS["seat"] + POINTS["floor"])]
    for setting in settings:
        command += ["--set", setting]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(path) as file:
        header = [name.strip('"') for name in file.readline().strip().split(",")]
        rows = [[float(value) for value in line.split(",")] for line in file if line.strip()]
    # The start from the static equilibrium is left out: a field record begins in motion.
    rows = [[row[0] - SETTLING] + row[1:] for row in rows if row[0] >= SETTLING - 1e-9]
    return header, rows


def sensed(value, rng):
    """What the sensor and its digitiser give for `value`: noise, clipping, 16-bit steps."""
    noisy = value + rng.gauss(0.0, NOISE)
    clipped = max(-RANGE, min(RANGE - LSB, noisy))
    return round(clipped / LSB) * LSB


def write_record(path, header, rows, columns, rng):
    indices = [header.index(column) for column in columns]
    with open(path, "w", newline="\n") as file:
        file.write("time [s],ax [m/s^2],ay [m/s^2],az [m/s^2]\n")
        for row in rows:
            values = [sensed(row[index], rng) for index in indices]
            file.write(f"{row[0]:.3f}," + ",".join(f"{value:.5f}" for value in values) + "\n")


def campaign_text(runs, comment):
    lines = [f"# {comment}", "# Made by scripts/make_example_campaign.py.", "", "[records]",
             'columns = ["ax", "ay", "az"]', "range = 40.0", f"noise = {NOISE}", "", "[settings]", 'model = "full_vehicle"', ""]
    for name, speed, road_class, _, _, _ in runs:
        stem = name_stem(name)
        lines += ["[[run]]", f'name = "{name}"', f'seat = "{stem}_seat.csv"', f'floor = "{stem}_floor.csv"',
                  f"speed_kmh = {speed}", f'road_class = "{road_class}"', ""]
    return "\n".join(lines)


def name_stem(name):
    return name.replace("field ", "").replace(", ", "_").replace(" km/h", "kmh").replace(" ", "_")


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join("examples", "campaign")
    harness = sys.argv[2] if len(sys.argv) > 2 else os.path.join("target", "debug", "harness")
    os.makedirs(folder, exist_ok=True)
    with tempfile.TemporaryDirectory() as scratch:
        for name, speed, road_class, road_seed, noise_seed, _ in RUNS:
            header, rows = simulate(harness, speed, road_class, road_seed, os.path.join(scratch, "run.csv"))
            rng = random.Random(noise_seed)
            stem = name_stem(name)
            for point, columns in POINTS.items():
                write_record(os.path.join(folder, f"{stem}_{point}.csv"), header, rows, columns, rng)
    fitted = [run for run in RUNS if not run[5]]
    held = [run for run in RUNS if run[5]]
    with open(os.path.join(folder, "CAMPAIGN.toml"), "w") as file:
        file.write(campaign_text(fitted, "The runs fitted: seat and floor, tri-axial, 200 Hz, the paper's sensors."))
    with open(os.path.join(folder, "HELD_OUT.toml"), "w") as file:
        file.write(campaign_text(held, "A run held out of the fit, to predict with the fitted machine."))


if __name__ == "__main__":
    main()
