#!/usr/bin/env bash
# Runs every test: installs what is missing, checks formatting and lints, builds and packs
# the FMU, runs the Rust tests of the whole workspace, then the fmpy conformance tests of the
# packed FMU and of the harness against fmpy.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cargo fmt --all --check
cargo clippy --workspace --all-targets --locked -- -D warnings
cargo xtask pack
cargo test --workspace --locked
cargo build --release --locked -p harness
.venv/bin/python -m pytest tests/fmpy -q
