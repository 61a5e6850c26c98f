#!/usr/bin/env python3
"""A threshold for the averaged liver strain, and how the injury answer moves with it.

Seed 001's injury threshold, 0.3, is an element value on the seed's fine mesh (liver elements of
about 4 mm^3); the averaged strain that blunt compares (docs/injury.md, "Averaged strain") is
lower than any element's, so 0.3 on it is a different, stricter criterion. This script reads
finished punch sweeps (`blunt sweep` output folders) and

  fit:     finds the thresholds on the averaged strain that give seed 001's injured / not
           pattern over its 15 punches (Table 2, ../shared/data/validation/
           torso_punch_reference.csv; simulated reference results, not measurements): the
           answer changes only where the threshold passes a case's peak, so it tries the middle
           of every interval between consecutive peaks (no case on the edge, where a small
           change of mesh would flip it) and takes the one with the fewest misclassified cases,
           then the injury times nearest the seed's (least squares);
  apply:   reports, at a given threshold, each case's injured / not, injury time and the lowest
           injurious speed per direction, for any sweep folder (a finer mesh, another torso).

The injury time is where the frames' peak averaged strain (injury.csv organ_peak_strain) first
reaches the threshold, interpolated linearly between the two frames around it, as
injury/injury_observer.cpp does; the guard on injured volume is not applied (the average over a
2 cm ball already takes out the single-element spikes it was made for).

  bench/torso/averaged_threshold.py fit REFERENCE_CSV SWEEP_DIR
  bench/torso/averaged_threshold.py apply THRESHOLD SWEEP_DIR [SWEEP_DIR...]
"""
import csv
import json
import math
import os
import sys


def read_cases(sweep_dir):
    """(direction, speed m/s) -> (times s, averaged peaks, element peaks) of each finished case."""
    cases = {}
    root = os.path.join(sweep_dir, "cases")
    for name in sorted(os.listdir(root)):
        folder = os.path.join(root, name)
        if name.endswith(".partial") or not os.path.exists(os.path.join(folder, "report.json")):
            continue
        with open(os.path.join(folder, "report.json")) as f:
            punch = json.load(f)["input"]["punch"]
        key = (punch["direction"]["value"], float(punch["speed"]["value"]))
        times, averaged, element = [], [], []
        with open(os.path.join(folder, "injury.csv")) as f:
            for row in csv.DictReader(f):
                times.append(float(row["time"]))
                averaged.append(float(row["organ_peak_strain"]))
                element.append(float(row["organ_peak_element_strain"]))
        cases[key] = (times, averaged, element)
    return cases


def crossing_time(times, strain, threshold):
    """First time the strain reaches the threshold (linear between frames); None if never."""
    for i, value in enumerate(strain):
        if value >= threshold:
            if i == 0:
                return times[0]
            t0, t1, s0 = times[i - 1], times[i], strain[i - 1]
            return t0 + (t1 - t0) * (threshold - s0) / (value - s0)
    return None


def read_reference(path):
    """(direction, speed) -> injury time in s, or None (no injury), from seed 001 Table 2."""
    reference = {}
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        for row in rows:
            t = row["liver_injury_time_ms"].strip()
            reference[(row["direction"], float(row["velocity_m_s"]))] = float(t) * 1e-3 if t else None
    return reference


def lowest_injurious(cases, threshold):
    lowest = {}
    for (direction, speed), (times, averaged, _) in sorted(cases.items()):
        if crossing_time(times, averaged, threshold) is not None:
            lowest.setdefault(direction, speed)
    return lowest


def score_of(threshold, shared, cases, reference):
    """(cases misclassified against the reference, RMS injury-time error in s)."""
    wrong, errors = 0, []
    for k in shared:
        t = crossing_time(cases[k][0], cases[k][1], threshold)
        if (t is None) != (reference[k] is None):
            wrong += 1
        elif t is not None:
            errors.append(t - reference[k])
    rms = math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else math.inf
    return wrong, rms


def fit(reference_csv, sweep_dir):
    reference = read_reference(reference_csv)
    cases = read_cases(sweep_dir)
    shared = sorted(set(cases) & set(reference))
    peaks = {k: max(cases[k][1]) for k in shared}
    injured = [k for k in shared if reference[k] is not None]
    spared = [k for k in shared if reference[k] is None]
    print(f"{len(shared)} cases with a seed 001 reference")
    print("case | averaged peak | element peak | seed 001 injury ms")
    for k in shared:
        t = reference[k]
        print(f"{k[0]} {k[1]:g} m/s | {peaks[k]:.4f} | {max(cases[k][2]):.4f} | "
              f"{'-' if t is None else f'{t * 1e3:.1f}'}")
    low = max((peaks[k] for k in spared), default=0.0)
    high = min((peaks[k] for k in injured), default=math.inf)
    if low < high:
        print(f"thresholds giving the seed's pattern: ({low:.4f}, {high:.4f}]")
    else:
        print(f"no threshold gives the seed's pattern: the highest uninjured peak {low:.4f} is "
              f"above the lowest injured one {high:.4f}")
    # The answer changes only where the threshold passes a case's peak: try the middle of every
    # interval between consecutive peaks (so that no case sits on the edge), and take the one
    # with the fewest misclassified cases, then the injury times nearest the seed's.
    edges = sorted(set(peaks.values()))
    middles = [0.5 * (a + b) for a, b in zip(edges, edges[1:])]
    threshold = min(middles, key=lambda t: score_of(t, shared, cases, reference))
    wrong, rms = score_of(threshold, shared, cases, reference)
    interval = next((a, b) for a, b in zip(edges, edges[1:]) if a < threshold <= b)
    print(f"chosen interval ({interval[0]:.4f}, {interval[1]:.4f}]")
    print(f"threshold {threshold:.4f}: {wrong} of {len(shared)} cases misclassified, "
          f"injury-time RMS error {rms * 1e3:.2f} ms over the cases both call injured")
    apply(threshold, [sweep_dir], reference)


def apply(threshold, sweep_dirs, reference=None):
    for sweep_dir in sweep_dirs:
        cases = read_cases(sweep_dir)
        print(f"\n{sweep_dir} at threshold {threshold:.4f} on the averaged strain")
        print("case | averaged peak | injury ms" + (" | seed 001 injury ms" if reference else ""))
        for k, (times, averaged, _) in sorted(cases.items()):
            t = crossing_time(times, averaged, threshold)
            line = f"{k[0]} {k[1]:g} m/s | {max(averaged):.4f} | {'-' if t is None else f'{t * 1e3:.2f}'}"
            if reference and k in reference:
                r = reference[k]
                line += f" | {'-' if r is None else f'{r * 1e3:.1f}'}"
            print(line)
        lowest = lowest_injurious(cases, threshold)
        directions = sorted({k[0] for k in cases})
        print("lowest injurious speed: " + ", ".join(
            f"{d} {lowest[d]:g} m/s" if d in lowest else f"{d} none in the sweep"
            for d in directions))


def main(argv):
    if len(argv) >= 4 and argv[1] == "fit":
        fit(argv[2], argv[3])
    elif len(argv) >= 4 and argv[1] == "apply":
        apply(float(argv[2]), argv[3:])
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
