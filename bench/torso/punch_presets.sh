#!/bin/bash
# Wall time of one 10 ms punch (the default case: lateral, 8 m/s, bare hand) at each torso
# preset, against the performance aims: coarse < 1 min, default < 10 min, paper < 1 h on a 2-core
# machine. Each preset is run twice: the first run meshes the torso into a fresh cache (its
# meshing time is the difference), the second finds the mesh there; the second is the figure.
# With -c CACHE the torso cache CACHE is used and kept (a preset already meshed there is not
# meshed again) and each preset runs once. Prints one line per run from report.json: preset,
# elements, steps, wall seconds, ns per element-step, energy error, phase seconds.
#   bench/torso/punch_presets.sh [-t THREADS] [-e END] [-c CACHE] [BLUNT] PRESET...
# Sample run: bench/torso/punch_presets.sh build/app/blunt coarse default paper
set -euo pipefail
threads=2; end="10 ms"; cache=""
while getopts "t:e:c:" opt; do
  case $opt in t) threads=$OPTARG ;; e) end=$OPTARG ;; c) cache=$OPTARG ;; *) exit 1 ;; esac
done
shift $((OPTIND - 1))
root=$(cd "$(dirname "$0")/../.." && pwd)
blunt=${1:-$root/build/app/blunt}
shift || true
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export BLUNT_ANATOMY_DATA=${BLUNT_ANATOMY_DATA:-$root/../shared/data/anatomy}
for preset in "$@"; do
  export BLUNT_CACHE=${cache:-$work/cache-$preset}
  attempts="meshing cached"
  [ -n "$cache" ] && attempts="once"
  for attempt in $attempts; do
    out=$work/out-$preset-$attempt
    start=$(date +%s.%N)
    OMP_NUM_THREADS=$threads "$blunt" run "$root/cases/default.toml" -o "$out" -q --no-figures \
      --set "torso.resolution=\"$preset\"" --set "torso.data=\"$BLUNT_ANATOMY_DATA\"" \
      --set "run.end_time=\"$end\"" > /dev/null || echo "$preset $attempt: blunt exited $?"
    stop=$(date +%s.%N)
    python3 - "$out/report.json" "$preset" "$attempt" "$start" "$stop" <<'PY'
import json, sys
path, preset, attempt, start, stop = sys.argv[1:]
r = json.load(open(path))
run = r["run"]
elements = r["model"]["elements"] if "elements" in r["model"] else None
print(f"{preset} {attempt}: elements {elements} steps {run['steps']} process {float(stop) - float(start):.1f} s "
      f"run {run['wall_seconds']:.1f} s ns/elem-step {run['ns_per_element_step']:.1f} "
      f"energy error {run['energy_error']:.4f} threads {run['threads']} phases "
      + " ".join(f"{k}={v:.1f}" for k, v in run["phase_seconds"].items()))
a = run.get("assembled_step")
if a:
    print(f"  assembled critical step {a['critical_dt']['value']:.4g} {a['critical_dt']['unit']}, "
          f"step factor {a['step_factor']:.3f}, {a['seconds']:.1f} s")
released = [(c["name"], c["released_nodes"], c["first_release_time"]) for c in run["contacts"]
            if c["released_nodes"] > 0]
print("  released nodes: " + (", ".join(f"{n} {k} from {t['value']:.4g} {t['unit']}"
                                       for n, k, t in released) or "none"))
if run["stop_reason"]:
    print("  stopped: " + run["stop_reason"])
PY
  done
done
