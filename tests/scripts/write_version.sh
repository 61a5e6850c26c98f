#!/usr/bin/env bash
# cmake/write_version.cmake names the commit a tree is at, "-dirty" when a tracked file has
# changed since, and "unknown" outside a repository: checked on a scratch repository.
set -euo pipefail
root="$1"
scratch="$2"
rm -rf "$scratch"
mkdir -p "$scratch/repo"
cd "$scratch/repo"
git init -q
git -c user.name=t -c user.email=t@t commit -q --allow-empty -m first
echo a >tracked.txt
git add tracked.txt
git -c user.name=t -c user.email=t@t commit -q -m second
head=$(git rev-parse --short=12 HEAD)
# SRC is where git runs and where the template is read (cmake/version.hpp.in, copied beside it and
# kept out of git's view); git looks no higher than the scratch folder (the build folder may lie
# inside blunt's own repository).
export GIT_CEILING_DIRECTORIES="$scratch"
write_in() { cmake -DSRC="$1" -DOUT="$scratch/version.hpp" -DPROJECT_VERSION=9.9.9 \
  -P "$root/cmake/write_version.cmake"; }
mkdir -p "$scratch/repo/cmake"
cp "$root/cmake/version.hpp.in" "$scratch/repo/cmake/"
echo cmake/ >>"$scratch/repo/.git/info/exclude"
write_in "$scratch/repo"
grep -q "git_hash = \"$head\";" "$scratch/version.hpp" || { echo "clean: $(cat "$scratch/version.hpp")"; exit 1; }
grep -q 'version_string = "9.9.9";' "$scratch/version.hpp" || { echo "version missing"; exit 1; }
echo b >>tracked.txt
write_in "$scratch/repo"
grep -q "git_hash = \"$head-dirty\";" "$scratch/version.hpp" || { echo "dirty: $(cat "$scratch/version.hpp")"; exit 1; }
mkdir -p "$scratch/plain/cmake"
cp "$root/cmake/version.hpp.in" "$scratch/plain/cmake/"
write_in "$scratch/plain"
grep -q 'git_hash = "unknown";' "$scratch/version.hpp" || { echo "no repo: $(cat "$scratch/version.hpp")"; exit 1; }
echo "write_version: clean, dirty and no repository named as expected"
