#!/usr/bin/env bash
# Runs every test: installs what is missing, checks formatting and lints, builds and packs
# the FMU (linux64 and win64), runs the Rust tests of the whole workspace (the win64 DLL's
# under wine), then the fmpy conformance tests of the packed FMU and of the harness against
# fmpy.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cargo fmt --all --check
cargo clippy --workspace --all-targets --locked -- -D warnings
cargo xtask pack
# The win64 DLL's tests run under wine (tests/win64.rs); SEAT_LINUX_ONLY=1 leaves them out.
if [ "${SEAT_LINUX_ONLY:-0}" != 1 ]; then
    cargo xtask build-win64 --panic-probe
    export SEAT_WIN64_TESTS=required
fi
cargo test --workspace --locked
cargo build --release --locked -p harness
.venv/bin/python -m pytest tests/fmpy -q
