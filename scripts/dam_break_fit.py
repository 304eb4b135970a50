#!/usr/bin/env python3
"""Where the dam-break front differs from a reference curve: in level or in time (docs/fluid.md,
"Dam break: the front's shape against the references").

Usage: scripts/dam_break_fit.py RUN_DIR [L WALL_X [T_MAX]] [--reference FILE.csv ...]
RUN_DIR: the output of `mpsfsi run cases/dam_break/scene.yaml --out RUN_DIR` (its fluid_front.csv).
L: column width (m, default 0.1); WALL_X: the left wall's surface (m, default -0.0025, the case at
l0 = L/20); T_MAX: last reference time used (default 3, as the case's check).
--reference: one more curve to compare with, in the refdata's form (lines "T,Z" after '#' comments,
the same normalisation); may be given several times.

For each reference in ../shared/refdata (Koshizuka & Oka 1996, Martin & Moyce 1952), Koshizuka &
Oka's MPS front (cases/dam_break/koshizuka_oka_1996_mps.csv) and each one given with --reference,
prints
- the RMS error of the case's check, sqrt(sum (Z - Z_ref)^2 / sum Z_ref^2) over the reference
  points with T <= T_MAX, Z = (front - WALL_X)/L, T = t sqrt(2 g / L), Z(T) interpolated linearly in
  the run's front (T = 0 left out, as the check does);
- the same with the reference's time axis scaled, Z(T / s) against Z_ref(T), for the s in
  [1, 1.4] (step 0.005) that fits best: a front that is right in shape but runs faster by s;
- the same with the reference's time axis shifted, Z(T - dT) (Z = 1 before the release), for the
  dT in [0, 0.8] (step 0.01) that fits best: a front that starts late (an experiment's gate).
These are diagnostics: the case's check stays the unshifted, unscaled RMS.
"""
import csv
import math
import os
import sys

G = 9.81


def load_front(run_dir, width, wall_x):
    # Rows without a front (an empty cell: no particle on the floor) are skipped.
    rows = [r for r in csv.DictReader(open(os.path.join(run_dir, "fluid_front.csv"))) if r["front_x"] != ""]
    t = [float(r["time"]) * math.sqrt(2.0 * G / width) for r in rows]
    z = [(float(r["front_x"]) - wall_x) / width for r in rows]
    return [0.0] + t, [1.0] + z  # the release: the front at the column's face


def interpolate(ts, zs, t):
    if t <= ts[0]:
        return zs[0]
    for k in range(1, len(ts)):
        if ts[k] >= t:
            a = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
            return zs[k - 1] + a * (zs[k] - zs[k - 1])
    raise SystemExit(f"dam_break_fit: the run ends at T = {ts[-1]:.3f}, before T = {t:.3f}: run it longer")


def load_reference(path, t_max):
    rows = [line.strip().split(",") for line in open(path) if line[:1].isdigit()]
    return [(float(a), float(b)) for a, b in rows if 0.0 < float(a) <= t_max]


def rms(points, model):
    return math.sqrt(sum((model(t) - z) ** 2 for t, z in points) / sum(z * z for _, z in points))


def main():
    args, extra = [], []
    argv = sys.argv[1:]
    while argv:
        a = argv.pop(0)
        if a == "--reference":
            if not argv:
                raise SystemExit("dam_break_fit: --reference needs a CSV file after it")
            extra.append(argv.pop(0))
        else:
            args.append(a)
    if not args or len(args) > 4:
        raise SystemExit(__doc__)
    run_dir = args[0]
    width = float(args[1]) if len(args) > 1 else 0.1
    wall_x = float(args[2]) if len(args) > 2 else -0.0025
    t_max = float(args[3]) if len(args) > 3 else 3.0
    ts, zs = load_front(run_dir, width, wall_x)
    here = os.path.dirname(os.path.abspath(__file__))
    refdata = os.path.join(here, "..", "..", "shared", "refdata")
    paths = [os.path.join(refdata, n)
             for n in ("dam_break_koshizuka_oka_1996.csv", "dam_break_martin_moyce_1952.csv")]
    paths += [os.path.join(here, "..", "cases", "dam_break", "koshizuka_oka_1996_mps.csv")] + extra
    for path in paths:
        if not os.path.isfile(path):
            raise SystemExit(f"dam_break_fit: no reference file {path}")
    for path in paths:
        name = os.path.basename(path)
        pts = load_reference(path, t_max)
        if not pts:
            raise SystemExit(f"dam_break_fit: {path} has no 'T,Z' line with 0 < T <= {t_max}")
        plain = rms(pts, lambda t: interpolate(ts, zs, t))
        scaled = min((rms(pts, lambda t, s=s: interpolate(ts, zs, t / s)), s)
                     for s in (1.0 + 0.005 * k for k in range(81)))
        shifted = min((rms(pts, lambda t, d=d: interpolate(ts, zs, t - d)), d)
                      for d in (0.01 * k for k in range(81)))
        print(f"{name}: RMS {100 * plain:.1f}% as is; {100 * scaled[0]:.1f}% with its time scaled by "
              f"1/{scaled[1]:.3f}; {100 * shifted[0]:.1f}% with its time shifted by {shifted[1]:.2f}")


if __name__ == "__main__":
    main()
