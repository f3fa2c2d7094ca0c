#!/usr/bin/env bash
# Installs what the build and the tests need on a fresh machine that has only the Rust
# toolchain, gcc and Python 3: libclang and clang's resource headers (for the bindgen run
# in fmi-sys's build script), the win64 tools, Chromium (for the dashboard's browser test)
# and a Python virtual environment with the pinned fmpy and Selenium.
# Safe to run again: it installs only what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

# What bindgen (through clang-sys) loads: libclang.so, libclang-N.so or libclang.so.N,
# never libclang-cpp.so.N (the C++ library some images ship, which bindgen cannot use).
have_libclang() {
    local candidates
    candidates="$(
        {
            ldconfig -p 2>/dev/null | awk '{print $NF}'
            ls /usr/lib/llvm-*/lib/libclang* /usr/lib/x86_64-linux-gnu/libclang* 2>/dev/null
            if [ -n "${LIBCLANG_PATH:-}" ]; then ls "$LIBCLANG_PATH"/libclang* 2>/dev/null; fi
        } | sed 's|.*/||' | sort -u
    )"
    grep -Eq '^libclang(-[0-9.]+)?\.so(\.[0-9.]+)*$' <<<"$candidates"
}

# clang's own headers (stddef.h, ...), which libclang needs to parse the FMI headers.
have_clang_resource_headers() {
    ls /usr/lib/llvm-*/lib/clang/*/include/stddef.h /usr/lib/clang/*/include/stddef.h \
        >/dev/null 2>&1
}

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

apt_updated=0
apt_install() {
    echo "bootstrap: installing $* with apt-get"
    if [ "$apt_updated" -eq 0 ]; then
        as_root apt-get update -qq
        apt_updated=1
    fi
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" \
        >/dev/null
}

if ! have_libclang || ! have_clang_resource_headers; then
    apt_install libclang-dev
    if ! have_libclang; then
        echo "bootstrap: libclang-dev is installed but no libclang.so was found" >&2
        exit 1
    fi
fi

# The win64 build and its tests: Debian's packaged Rust toolchain with the standard
# library's source (rustup has only Linux targets here), MinGW-w64's linker and wine
# (see xtask/src/windows.rs). Only what is missing; SEAT_LINUX_ONLY=1 skips them.
if [ "${SEAT_LINUX_ONLY:-0}" != 1 ]; then
    missing=()
    for package in rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64 wine64; do
        if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$package")
        fi
    done
    if [ "${#missing[@]}" -gt 0 ]; then
        apt_install "${missing[@]}"
    fi
fi

# The dashboard's browser test (tests/browser): the system's Chromium and its driver.
if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; then
    apt_install chromium chromium-driver
fi

if [ ! -x .venv/bin/python ]; then
    echo "bootstrap: creating the Python virtual environment .venv"
    python3 -m venv .venv
fi
if ! .venv/bin/python -m pip install --quiet --disable-pip-version-check \
    -r tests/fmpy/requirements.txt -r tests/browser/requirements.txt; then
    echo "bootstrap: installing the Python test requirements failed" >&2
    exit 1
fi
