#!/usr/bin/env bash
# Runs every test: installs what is missing, builds and packs the FMU (linux64 and win64),
# runs the Rust tests of the whole workspace (the win64 DLL's under wine), then the fmpy
# conformance tests of the packed FMU and of the harness against fmpy, and the monitor's
# dashboard in a headless browser. Formatting and lints are scripts/lint.sh's (CI runs both).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
# The win64 DLLs' tests run under wine (tests/win64.rs) on the DLLs this run builds (older
# ones fail them); SEAT_LINUX_ONLY=1 leaves them out, and the run says so at its end.
SEAT_WIN64_BUILT_SINCE="$(date +%s)"
export SEAT_WIN64_BUILT_SINCE
if [ "${SEAT_LINUX_ONLY:-0}" = 1 ]; then
    cargo xtask pack --linux-only
else
    cargo xtask pack
    cargo xtask build-win64 --panic-probe
    export SEAT_WIN64_TESTS=required
fi
cargo test --workspace --locked
# The fmpy tests run the harness of the test build above (the same code as the release build,
# unoptimised: its traces are the same bits, and the 6-minute release link is saved; the
# FMUs they load are the packed release libraries). `cargo test` built it for the harness's
# own integration tests; building it again alone would rebuild its crates with other
# features, for nothing.
test -x target/debug/harness || cargo build --locked -p harness
# The conftest fails the run on any skipped test (SEAT_ALLOW_SKIPS=1 lets them pass).
HARNESS_BIN="$PWD/target/debug/harness" .venv/bin/python -m pytest tests/fmpy -q -rs
# The dashboard in Chromium: the page shows the figures the JSON stream gives; its
# screenshot is target/dashboard.png.
HARNESS_BIN="$PWD/target/debug/harness" .venv/bin/python -m pytest tests/browser -q -rs
if [ "${SEAT_LINUX_ONLY:-0}" = 1 ]; then
    echo "test.sh: WIN64 LEFT OUT: SEAT_LINUX_ONLY=1 was set, so the win64 DLLs were neither" >&2
    echo "test.sh: built nor tested (tests/win64.rs passed without running). Unset it to test them." >&2
fi
