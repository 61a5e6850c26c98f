#!/usr/bin/env bash
# Installs the Debian packages blunt needs (once), then configures and builds it in Release into
# build/. Warnings are errors (-Wall -Wextra -Werror), as in CI.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBLUNT_WERROR=ON
cmake --build build -j "$(nproc)"
