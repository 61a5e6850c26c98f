#!/bin/bash
# 1 vs 2 threads on the liver drop case (cases/examples/liver_drop_hl1.toml, HL1), shortened to END, for one or
# more blunt executables, with the default and the passive OpenMP wait policy, optionally beside
# a busy process (`yes` pinned to CPU 1). Runs are interleaved and repeated; prints every wall
# time (report.json run.wall_seconds) and the per-configuration minimum.
#   bench/liver_threads.sh [-e END] [-r REPEATS] [-b] BLUNT...
# Sample run (baseline beside the current build, with a busy neighbour):
#   bench/liver_threads.sh -e "5 ms" -r 3 -b BASELINE/app/blunt build/app/blunt
set -euo pipefail
end="5 ms"; repeats=3; busy=0
while getopts "e:r:b" opt; do
  case $opt in e) end=$OPTARG ;; r) repeats=$OPTARG ;; b) busy=1 ;; *) exit 1 ;; esac
done
shift $((OPTIND - 1))
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"; [ -n "${busy_pid:-}" ] && kill "$busy_pid" 2>/dev/null || true' EXIT
ln -s "$root/cases/data" "$work/data"
sed "s/^end_time = .*/end_time = \"$end\"/; s/^frame_interval = .*/frame_interval = \"$end\"/; s|\.\./data/|data/|" \
  "$root/cases/examples/liver_drop_hl1.toml" > "$work/case.toml"
if [ "$busy" = 1 ]; then taskset -c 1 yes > /dev/null & busy_pid=$!; fi
results="$work/results.txt"
for ((r = 0; r < repeats; ++r)); do
  for exe in "$@"; do
    for policy in default passive; do
      for threads in 1 2; do
        out="$work/out"
        rm -rf "$out"
        if [ $policy = passive ]; then export OMP_WAIT_POLICY=passive; else unset OMP_WAIT_POLICY; fi
        OMP_NUM_THREADS=$threads taskset -c 0,1 "$exe" run "$work/case.toml" -o "$out" -q > /dev/null
        wall=$(python3 -c "import json,sys; print(json.load(open('$out/report.json'))['run']['wall_seconds'])")
        echo "$exe $policy $threads $wall" | tee -a "$results"
      done
    done
  done
done
echo "minimum wall seconds (exe policy threads):"
sort -k1,1 -k2,2 -k3,3n -k4,4g "$results" | awk '!seen[$1" "$2" "$3]++'
