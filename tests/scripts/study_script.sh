#!/usr/bin/env bash
# scripts/study.sh names real studies: every set file its commands read exists, every effect a
# command asks for is declared by that set, and an unknown study name exits 2 with a message.
set -euo pipefail
root="$1"
cd "$root"
list=$(scripts/study.sh --list)
studies=$(grep -c '^    blunt ' <<<"$list")
[[ "$studies" -ge 20 ]] || { echo "expected the 20-odd studies, found $studies"; exit 1; }
failures=0
while read -r command; do
  set_file=$(grep -o 'cases/validation/[a-z0-9_]*\.toml' <<<"$command" | head -1)
  if [[ ! -f "$set_file" ]]; then
    echo "missing set file $set_file in: $command"
    failures=$((failures + 1))
    continue
  fi
  effects=$(sed -n 's/.*--effects \([^ ]*\).*/\1/p' <<<"$command" | tr -d '\\' | tr ',' ' ')
  for effect in $effects; do
    if ! grep -A1 '^\[\[effect\]\]' "$set_file" | grep -q "^name = \"$effect\""; then
      echo "$set_file declares no effect '$effect' (in: $command)"
      failures=$((failures + 1))
    fi
  done
done < <(grep '^    blunt ' <<<"$list")
if scripts/study.sh no_such_study 2>/tmp/study_err.$$; then
  echo "an unknown study name exited 0"
  failures=$((failures + 1))
elif ! grep -q "no study named 'no_such_study'" /tmp/study_err.$$; then
  echo "an unknown study name gave no clear message"
  failures=$((failures + 1))
fi
rm -f /tmp/study_err.$$
[[ "$failures" -eq 0 ]] && echo "$studies studies, every set file and effect found"
exit "$failures"
