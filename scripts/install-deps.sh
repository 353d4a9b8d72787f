#!/usr/bin/env bash
# Installs, with apt, the Debian 12 packages rampart builds and tests with.
#
# Idempotent: a package already installed is left alone, and `apt-get update` runs only when something is
# missing. Needs root (or passwordless sudo) only when there is something to install.
#
#   scripts/install-deps.sh            # everything the build, the tests and the demo need
#   scripts/install-deps.sh --check    # list what is missing and exit 1 if anything is
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang clang-format libclang-rt-14-dev ccache
  # core libraries
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libpng-dev
  # GR(1) synthesis
  libbdd-dev
  # adapters: point clouds, OctoMaps, tags
  libpcl-dev liboctomap-dev libapriltag-dev
  # rampart batch over MPI ranks (docs/batch.md): Open MPI, its headers and mpirun
  libopenmpi-dev openmpi-bin
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev python3
  # web viewer tests (tests/web): Debian's Chromium, driven headless by npm's playwright-core (it never
  # downloads a browser of its own); node and npm come with the machine
  chromium
  # mission log schema validation (tests/viz): docs/mission-log.schema.json with python3-jsonschema
  python3-jsonschema
  # Python bindings (python/, docs/python.md) and their tests and example
  pybind11-dev python3-numpy python3-pytest python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi
if [[ "${1:-}" == "--check" ]]; then
  echo "missing: ${missing[*]}"
  exit 1
fi

echo "install-deps: installing ${#missing[@]} package(s): ${missing[*]}" >&2
sudo=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
    sudo=(sudo -n)
  else
    echo "install-deps: these packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2
