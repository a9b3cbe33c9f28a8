#!/usr/bin/env bash
# Installs the Debian 12 packages scribble needs, only those missing (fast when all are there).
# Run as root (or with sudo available). Usage: scripts/install-deps.sh [--dev]
#   --dev  also the tools .ci/run uses (clang-format, rsvg-convert, Ghostscript), the plotter
#          clients of tests/clients/: hp2xx, Node.js with npm (Debian's, unless a node and an
#          npm are already on PATH), and the npm packages pinned in tests/clients/ and
#          tests/studio/ package-lock.json (npm ci, again only when they are not installed
#          yet); and Debian's chromium, which the studio's browser test drives
set -euo pipefail
cd "$(dirname "$0")/.."
dev=false
if [[ "${1:-}" == "--dev" ]]; then dev=true; fi
packages=(build-essential cmake pkg-config libpng-dev libjpeg-dev libcairo2-dev libcgal-dev
          libeigen3-dev libcli11-dev libgtest-dev libbenchmark-dev)
packages+=(libcpp-httplib-dev nlohmann-json3-dev)  # scribble studio
if $dev; then
  packages+=(clang-format librsvg2-bin ghostscript hp2xx)
  packages+=(chromium)  # the studio's browser test (tests/studio/browser.test.js)
fi
packages+=(python3-dev python3-numpy python3-pytest pybind11-dev)  # the Python module (python/)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if $dev; then
  command -v node >/dev/null || missing+=(nodejs)
  command -v npm >/dev/null || missing+=(npm)
fi
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
if ((${#missing[@]} > 0)); then
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if $dev; then
  # The client and studio tests' npm packages, exactly as locked; a copy of the lock file
  # marks them done.
  for clients in tests/clients tests/studio; do
    if ! cmp -s "$clients/package-lock.json" "$clients/node_modules/.scribble-installed-lock"; then
      echo "install-deps: npm ci in $clients" >&2
      (cd "$clients" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error >/dev/null)
      cp "$clients/package-lock.json" "$clients/node_modules/.scribble-installed-lock"
    fi
  done
fi
