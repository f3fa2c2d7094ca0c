#!/usr/bin/env python3
"""Writes the example records of examples/records: one minute each, in the layouts vibration
meters and spreadsheets export, with only Python's standard library. The same seed gives the
same files on every run.

The three records of one working day (field work, headland turns, road transport, each with
the columns X, Y, Z) are in the folder `day`.

The signals are seat accelerations of a tractor-like ride: Gaussian noise through a resonance
(z near 2.5 Hz, x and y near 1.2 and 1.8 Hz) plus a few decaying shocks on the road record.

    python3 scripts/make_example_records.py [folder]
"""
import math
import os
import random
import struct
import sys
import wave

RATE = 1000.0
SECONDS = 60.0
G = 9.80665


def resonant_noise(rng, count, rate, frequency, damping, rms):
    """Gaussian white noise through a second-order resonator, scaled to `rms` (m/s2)."""
    omega = 2.0 * math.pi * frequency / rate
    r = math.exp(-damping * omega)
    a1, a2 = -2.0 * r * math.cos(omega * math.sqrt(1.0 - damping * damping)), r * r
    y1 = y2 = 0.0
    values = []
    for _ in range(count):
        y = rng.gauss(0.0, 1.0) - a1 * y1 - a2 * y2
        y2, y1 = y1, y
        values.append(y)
    mean = sum(values) / count
    scale = rms / math.sqrt(sum((v - mean) ** 2 for v in values) / count)
    return [(v - mean) * scale for v in values]


def shocks(count, rate, times, peak, frequency=4.0, decay=3.0):
    """Decaying oscillations starting at `times` (s), `peak` m/s2 high."""
    values = [0.0] * count
    for start in times:
        first = int(start * rate)
        for n in range(first, min(count, first + int(2.0 * rate))):
            t = (n - first) / rate
            values[n] += peak * math.exp(-decay * t) * math.sin(2.0 * math.pi * frequency * t)
    return values


def axes(seed, rate, z_rms, shock_times=()):
    rng = random.Random(seed)
    count = int(SECONDS * rate)
    x = resonant_noise(rng, count, rate, 1.2, 0.25, 0.35 * z_rms)
    y = resonant_noise(rng, count, rate, 1.8, 0.25, 0.3 * z_rms)
    z = resonant_noise(rng, count, rate, 2.5, 0.2, z_rms)
    if shock_times:
        bump = shocks(count, rate, shock_times, 16.0 * z_rms)
        z = [a + b for a, b in zip(z, bump)]
    return x, y, z


def seat_suspension(floor, rate, frequency=1.5, damping=0.3):
    """The seat's response to the floor through a suspension of natural `frequency` and
    `damping`: H(s) = (2ζωs + ω²)/(s² + 2ζωs + ω²), by the bilinear transform."""
    omega = 2.0 * math.tan(math.pi * frequency / rate) * rate
    c = 2.0 * rate
    b = [2 * damping * omega * c + omega ** 2, 2 * omega ** 2, omega ** 2 - 2 * damping * omega * c]
    a = [c * c + 2 * damping * omega * c + omega ** 2, 2 * omega ** 2 - 2 * c * c,
         c * c - 2 * damping * omega * c + omega ** 2]
    b = [value / a[0] for value in b]
    a = [1.0, a[1] / a[0], a[2] / a[0]]
    x1 = x2 = y1 = y2 = 0.0
    seat = []
    for x in floor:
        y = b[0] * x + b[1] * x1 + b[2] * x2 - a[1] * y1 - a[2] * y2
        x2, x1, y2, y1 = x1, x, y1, y
        seat.append(y)
    return seat


def write(path, text):
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.write(text)


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "examples", "records")
    day = os.path.join(folder, "day")
    os.makedirs(day, exist_ok=True)
    count = int(SECONDS * RATE)

    # Field work, as a European spreadsheet writes it: semicolons, decimal commas.
    x, y, z = axes(1, RATE, 0.55)
    lines = ["Zeit [s];X [m/s²];Y [m/s²];Z [m/s²]"]
    for n in range(count):
        lines.append(f"{n / RATE:.3f};{x[n]:.5f};{y[n]:.5f};{z[n]:.5f}".replace(".", ","))
    write(os.path.join(day, "field_semicolon.csv"), "\n".join(lines) + "\n")

    # Headland turns, from a meter: a metadata preamble, a header and a units row.
    x, y, z = axes(2, RATE, 0.35)
    lines = [
        "Instrument,Seat pad accelerometer SAE J1013",
        "Serial number,20931",
        "Date,2026-09-14 10:32:05",
        "Calibration,2026-09-01",
        "Operator,field team",
        "",
        "Time,X,Y,Z",
        "s,m/s^2,m/s^2,m/s^2",
    ]
    for n in range(count):
        lines.append(f"{n / RATE:.3f},{x[n]:.5f},{y[n]:.5f},{z[n]:.5f}")
    write(os.path.join(day, "headland_preamble.csv"), "\n".join(lines) + "\n")

    # Road transport in g, with shocks: the crest factor is above 9.
    x, y, z = axes(3, RATE, 0.45, shock_times=(12.0, 31.5, 47.2))
    lines = ["time,X [g],Y [g],Z [g]"]
    for n in range(count):
        lines.append(f"{n / RATE:.3f},{x[n] / G:.6f},{y[n] / G:.6f},{z[n] / G:.6f}")
    write(os.path.join(day, "road_in_g.csv"), "\n".join(lines) + "\n")

    # No time column: read with --rate 1000.
    x, y, z = axes(4, RATE, 0.5)
    lines = ["ax,ay,az"]
    for n in range(count):
        lines.append(f"{x[n]:.5f},{y[n]:.5f},{z[n]:.5f}")
    write(os.path.join(folder, "rate_only.csv"), "\n".join(lines) + "\n")

    # 1024 Hz with time stamps in milliseconds rounded to 3 decimals.
    rate = 1024.0
    x, y, z = axes(5, rate, 0.5)
    lines = ["Time [ms],X,Y,Z"]
    for n in range(int(SECONDS * rate)):
        lines.append(f"{1000.0 * n / rate:.3f},{x[n]:.5f},{y[n]:.5f},{z[n]:.5f}")
    write(os.path.join(folder, "milliseconds_1024hz.csv"), "\n".join(lines) + "\n")

    # The floor under the seat and the seat, measured together (for SEAT %): the floor
    # broadband up to 20 Hz, the seat through a 1.5 Hz suspension.
    rng = random.Random(7)
    floor = [a + b for a, b in zip(resonant_noise(rng, count, RATE, 3.0, 0.5, 0.8),
                                   resonant_noise(rng, count, RATE, 12.0, 0.5, 0.3))]
    seat = seat_suspension(floor, RATE)
    lines = ["time,floor_z,seat_z"]
    for n in range(count):
        lines.append(f"{n / RATE:.3f},{floor[n]:.5f},{seat[n]:.5f}")
    write(os.path.join(folder, "floor_and_seat.csv"), "\n".join(lines) + "\n")

    # A meter's WAV export: three 16-bit channels (x, y, z), full scale 4 g.
    x, y, z = axes(6, RATE, 0.5)
    full_scale = 4.0 * G
    frames = bytearray()
    for n in range(count):
        for value in (x[n], y[n], z[n]):
            frames += struct.pack("<h", max(-32768, min(32767, round(value / full_scale * 32768))))
    with wave.open(os.path.join(folder, "meter_4g.wav"), "wb") as file:
        file.setnchannels(3)
        file.setsampwidth(2)
        file.setframerate(int(RATE))
        file.writeframes(bytes(frames))


if __name__ == "__main__":
    main()
