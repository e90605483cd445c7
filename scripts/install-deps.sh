#!/usr/bin/env bash
# Installs the Debian packages Freeboard builds, tests and plots with, only those that are missing.
# Idempotent and silent when everything is present; needs root (or sudo) only when something is missing.
# --ci adds the linters of the house checks (clang-format and clang-tidy, 14 on Debian 12; docs/house-checks.md),
# which `make demo` and `make test` do not need.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libsundials-dev libhdf5-dev catch2 libtomlplusplus-dev libcli11-dev libomp-dev
  python3-numpy python3-h5py python3-matplotlib
)
if [ "${1:-}" = "--ci" ]; then
  packages+=(clang-format clang-tidy)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
as_root=()
[ "$(id -u)" -ne 0 ] && as_root=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq >/dev/null
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
