#!/usr/bin/env bash
# Installs the Debian packages blunt needs (once), then configures and builds it in Release into
# build/. Warnings are errors (-Wall -Wextra -Werror), as in CI. ccache is used when installed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBLUNT_WERROR=ON "${launcher[@]}"
cmake --build build -j "$(nproc)"
