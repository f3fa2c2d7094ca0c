#!/usr/bin/env bash
# Checks formatting and lints (rustfmt, clippy with warnings as errors) over the workspace.
# CI runs it before the test run (scripts/test.sh), which leaves it out to stay within its
# time; run it before a commit.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cargo fmt --all --check
cargo clippy --workspace --all-targets --locked -- -D warnings
