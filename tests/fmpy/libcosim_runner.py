"""Runs an SSP 1.0 system in libcosim (the Open Simulation Platform's master, through
libcosimpy) and returns the traces of chosen signals, as the second master the harness's
`cosim` is checked against.

libcosim's fixed-step algorithm (src/cosim/algorithm/fixed_step_algorithm.cpp) steps every
FMU from the values passed at the end of the previous step (Jacobi) and initialises with as
many rounds of passing values as there are FMUs; its time is integer nanoseconds. Row k of a
trace is t_k = k·h: row 0 the values after initialisation, row k > 0 those read right after
the k-th fmi2DoStep, before the values of that step are passed on.

libcosim 0.11 drops FMI 2.0 Enumeration variables (src/cosim/fmi/v2/fmu.cpp) and aborts on
an ssv:Enumeration value (src/cosim/ssp/ssp_parser.cpp). FMI 2.0 sets an Enumeration with
fmi2SetInteger, so `integer_variant` writes a copy of a system in which the FMUs declare
their Enumeration variables as Integer and the SSD gives their values as ssv:Integer: the
binaries and everything else are unchanged.
"""

from __future__ import annotations

import ctypes
import re
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

NANOSECONDS = 1_000_000_000


def enumeration_items(description: str) -> dict[str, dict[str, int]]:
    """{type name: {item name: value}} of a model description."""
    root = ET.fromstring(description)
    items: dict[str, dict[str, int]] = {}
    for simple_type in root.iter("SimpleType"):
        enumeration = simple_type.find("Enumeration")
        if enumeration is not None:
            items[simple_type.get("name")] = {
                item.get("name"): int(item.get("value")) for item in enumeration.iter("Item")
            }
    return items


def integer_variant(ssp: Path, folder: Path) -> Path:
    """Unpacks `ssp` into `folder` with its Enumerations as Integers (see the module's
    documentation); returns the folder."""
    with zipfile.ZipFile(ssp) as archive:
        archive.extractall(folder)
    variable_types: dict[str, dict[str, dict[str, int]]] = {}
    for fmu in sorted((folder / "resources").glob("*.fmu")):
        with zipfile.ZipFile(fmu) as archive:
            entries = {name: archive.read(name) for name in archive.namelist()}
        description = entries["modelDescription.xml"].decode()
        types = enumeration_items(description)
        root = ET.fromstring(description)
        variable_types[fmu.name] = {
            variable.get("name"): types[variable.find("Enumeration").get("declaredType")]
            for variable in root.iter("ScalarVariable")
            if variable.find("Enumeration") is not None
        }
        entries["modelDescription.xml"] = re.sub(
            r'<Enumeration declaredType="[^"]*"', "<Integer", description
        ).encode()
        with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as archive:
            for name, data in entries.items():
                archive.writestr(name, data)
    ssd = folder / "SystemStructure.ssd"
    text = ssd.read_text()
    # Each Enumeration value of a component's parameters becomes its item's number.
    def component_block(match: re.Match) -> str:
        block = match.group(0)
        source = re.search(r'source="resources/([^"]+)"', block).group(1)
        variables = variable_types.get(source, {})

        def parameter(found: re.Match) -> str:
            name, item = found.group(1), found.group(2)
            return f'<ssv:Parameter name="{name}"><ssv:Integer value="{variables[name][item]}"/>'

        return re.sub(
            r'<ssv:Parameter name="([^"]+)"><ssv:Enumeration value="([^"]+)"/>', parameter, block
        )

    text = re.sub(r"<ssd:Component .*?</ssd:Component>", component_block, text, flags=re.S)
    if "ssv:Enumeration" in text:
        raise ValueError("an ssv:Enumeration value outside the SSD's components remains")
    ssd.write_text(text)
    return folder


def run(system: Path, signals: list[str], step: float, stop: float) -> dict[str, list[float]]:
    """The traces of `signals` (COMPONENT.VARIABLE, Real or Integer) from t = 0 to `stop`
    with the communication step `step`, and "time", in libcosim."""
    from libcosimpy._internal import get_last_error_message, libcosimc, wrap_function
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.FATAL)
    step_ns = round(step * NANOSECONDS)
    steps, remainder = divmod(round(stop * NANOSECONDS), step_ns)
    if remainder:
        raise ValueError(f"{stop} s is not a whole number of {step} s steps")
    execution = CosimExecution.from_ssp_file(str(system), step_size=step_ns)
    slaves = {info.name.decode(): info.index for info in execution.slave_infos()}
    observer = CosimObserver.create_time_series(buffer_size=steps + 1)
    assert execution.add_observer(observer), get_last_error_message()
    resolved = []
    for signal in signals:
        component, variable = signal.split(".", 1)
        index = slaves[component]
        found = [
            description
            for description in execution.slave_variables(index)
            if description.name.decode() == variable
        ]
        if not found:
            raise KeyError(f"libcosim has no variable {signal}")
        kind = CosimVariableType(found[0].type)
        assert observer.start_time_series(index, found[0].reference, kind)
        resolved.append((index, found[0].reference, kind))
    if not execution.step(steps):
        raise RuntimeError(f"libcosim's run failed: {get_last_error_message()}")
    traces: dict[str, list[float]] = {"time": [k * step_ns / NANOSECONDS for k in range(steps + 1)]}
    for signal, (index, reference, kind) in zip(signals, resolved):
        # libcosimpy's time_series_real_samples drops the last sample when step 0 is among
        # them: the C function is called directly.
        real = kind is CosimVariableType.REAL
        value_type = ctypes.c_double if real else ctypes.c_int
        get = wrap_function(
            libcosimc(),
            "cosim_observer_slave_get_real_samples" if real else "cosim_observer_slave_get_integer_samples",
            restype=ctypes.c_int64,
            argtypes=[ctypes.c_void_p, ctypes.c_int, ctypes.c_uint32, ctypes.c_int64, ctypes.c_size_t,
                      ctypes.POINTER(value_type), ctypes.POINTER(ctypes.c_int64), ctypes.POINTER(ctypes.c_int64)],
        )
        values = (value_type * (steps + 1))()
        step_numbers = (ctypes.c_int64 * (steps + 1))()
        times = (ctypes.c_int64 * (steps + 1))()
        count = get(ctypes.cast(observer.ptr(), ctypes.c_void_p), index, reference, 0, steps + 1,
                    values, step_numbers, times)
        if count != steps + 1 or list(step_numbers) != list(range(steps + 1)):
            raise RuntimeError(f"libcosim recorded {count} samples of {signal}, not {steps + 1}")
        traces[signal] = [float(value) for value in values]
    return traces


if __name__ == "__main__":
    # python libcosim_runner.py SYSTEM STEP STOP SIGNAL... : prints the traces as CSV.
    system, step, stop, *names = sys.argv[1:]
    result = run(Path(system), names, float(step), float(stop))
    print(",".join(["time", *names]))
    for row in zip(*(result[name] for name in ["time", *names])):
        print(",".join(repr(value) for value in row))
