# Runs every check of the project (`cargo xtask test`: formatting, lints, actionlint,
# the native tests, the bindings in headless Chromium and the page end to end) on every
# push to main and every pull request.
#
# The job runs in Debian's Rust image on the ubuntu-latest runner: `cargo xtask` installs
# what it needs with apt-get as root (Chromium and its WebDriver, binaryen, python3-venv),
# actionlint from PyPI and the wasm-bindgen command line of the locked version with
# cargo, exactly as on a fresh Debian machine, so CI follows the README's path.
name: CI

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: ci-${{ github.ref }}
  cancel-in-progress: true

jobs:
  test:
    runs-on: ubuntu-latest
    container:
      image: rust:1.95-bookworm
      # Chromium needs more shared memory than Docker's default 64 MB.
      options: --shm-size=2g
    timeout-minutes: 120
    steps:
      - uses: actions/checkout@v6

      - name: Rust components and the wasm32 target
        run: |
          rustup component add rustfmt clippy
          rustup target add wasm32-unknown-unknown

      - name: Cache cargo's registry, installed tools and the build
        uses: actions/cache@v5
        with:
          path: |
            /usr/local/cargo/registry
            /usr/local/cargo/bin/wasm-bindgen*
            target
          key: ci-${{ runner.os }}-${{ hashFiles('Cargo.lock') }}
          restore-keys: ci-${{ runner.os }}-

      - name: cargo xtask test
        run: cargo xtask test
