#!/usr/bin/env python3
"""docs/results_walking.md (the "Walking (paper 4.3)" section of docs/results.md) from the runs of
scripts/results_walking.

  results_walking_report.py RUNS OUT_MD RESULTS_MD   write OUT_MD and splice it into RESULTS_MD
  results_walking_report.py --walks RUN_DIR          exit 0 if that run's walk completed
"""
import csv
import json
import math
import os
import re
import sys

SECTION = "## Walking (paper 4.3)"
# label -> what it is (the settings of scripts/results_walking, in its order)
SETTINGS = {
    "fixed": "`wblc_fixed`",
    "adaptive": "`wblc_adaptive`, the paper's law and estimate (eqs. 15-17 with the velocity difference, planned contacts)",
    "fixed_measured_dcm": "`fixed` with the CoM reference restarted from the measured DCM at every touchdown (`walking.com_restart: measured_dcm`, the authors' replanning; the others keep `reference`)",
    "adaptive_measured_dcm": "`adaptive` with `walking.com_restart: measured_dcm`",
    "fixed_force": "`fixed` with touchdown by force (`walking.touchdown: force`: after half the swing, \\|Fz\\| >= 10 N on the swing foot ends it)",
    "adaptive_force": "`adaptive` with touchdown by force (`walking.touchdown: force`)",
    "adaptive_eq15": "`adaptive` with eq. (15) as printed (`estimate_acceleration: paper`)",
    "adaptive_dynamics": "`adaptive` with the estimate from the dynamics (`estimate_contacts: dynamics`)",
    "invariant": "`adaptive` with `law: invariant`",
    "invariant_support": "`invariant` with `support_weight: on` (surface contacts: the CoP margin of each planned foot wrench)",
    "stiffness": "`adaptive` with `law: stiffness` (a law that reads F^) and the estimate from the dynamics",
    "lean": "`robots/valkyrie/wblc_adaptive_lean.yaml`: `estimate_contacts: dynamics` + `push_lean` + `damping_ratio: nominal` (no (35) re-tuning of the nominal damping)",
    "lean_zeta15": "`lean` with the reference's `damping_ratio: 1.5`",
    "lean_feedforward": "`lean` + `push_feedforward`",
}
ESTIMATE_ONLY = ("adaptive_eq15", "adaptive_dynamics")  # the same motion as `adaptive`
PUSH_WINDOW = (7.0, 8.4)  # [s] inside the push, before the earliest fall of these runs


def rows(path):
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def summary(run_dir):
    path = os.path.join(run_dir, "summary.json")
    try:
        return json.load(open(path))
    except (OSError, ValueError):
        return None


def survived(s):
    """A run survives a walking push when it did not fall and its walk completed."""
    return s is not None and s["outcome"] == "completed" and s.get("walking", {}).get("completed", False)


def num(v, f="{:.4g}"):
    try:
        x = float(v)
    except (TypeError, ValueError):
        return "n/a"
    return "n/a" if x != x else f.format(x)


def cell(s):
    """One run in words: outcome, when, how far the walk got, the walking figures."""
    if s is None:
        return "not run"
    w = s.get("walking")
    if w is None:
        return s["outcome"] + " (no walking plan published)"
    if s["outcome"] != "completed":
        text = f"{s['outcome']} at {num(s['end_time'], '{:.2f}')} s"
    else:
        text = "walks" if w["completed"] else "walk not completed (" + ", ".join(w["failed_checks"]) + ")"
    text += f"; IAE {num(w['com_iae'], '{:.3f}')} m s"
    if w["feet_available"]:
        text += f", placement {num(1000 * (w['placement_error_max'] or math.nan), '{:.0f}')} mm, " \
                f"slip {num(1000 * (w['slip_max'] or math.nan), '{:.0f}')} mm"
    return text


def threshold(d):
    """(survived, fell, runs, monotonic, reached max) under the walk criterion, or None."""
    pts = sorted((float(r["amplitude"]), survived(summary(os.path.join(d, r["dir"]))))
                 for r in rows(os.path.join(d, "threshold.csv")))
    if not pts:
        return None
    fell = min([a for a, ok in pts if not ok], default=float("inf"))
    return dict(survived=max([a for a, ok in pts if ok and a < fell], default=0.0), fell=fell, runs=len(pts),
                monotonic=not any(ok and a > fell for a, ok in pts), reached_max=fell == float("inf"))


def bound(runs, side):
    """The causal LIP bound [N] that `pushbench bound` printed for a push along world -y (neg) or +y
    (pos), or None."""
    path = os.path.join(runs, "bound.txt")
    if not os.path.exists(path):
        return None
    want = "-1.000" if side == "neg" else "+1.000"
    for line in open(path):
        m = re.match(r"\s*\(\+?-?0\.000, ([+-]1\.000)\)\s+([0-9.]+) N", line)
        if m and m.group(1) == want:
            return float(m.group(2))
    return None


# ---- logs -------------------------------------------------------------------------------------

def load(run_dir):
    try:
        import h5py
        import numpy as np
    except ImportError:
        return None
    path = os.path.join(run_dir, "log.h5")
    if not os.path.exists(path):
        return None
    with h5py.File(path, "r") as f:
        cols = {}
        for g in f.attrs["groups"]:
            data = f[g][:]
            for i, c in enumerate(f[g].attrs["channels"]):
                cols[str(c)] = data[i]
    return cols


def external(c):
    """The true external force on the robot per row, aligned with est.force (the estimate of row k is
    the interval [t_k-1, t_k), i.e. what row k-1 logs as applied)."""
    import numpy as np
    f = np.zeros((len(c["time"]), 3))
    i = 0
    while f"dist.{i}.force.x" in c:
        f += np.stack([c[f"dist.{i}.force.{a}"] for a in "xyz"], 1)
        i += 1
    f += np.stack([c[f"harness.force.{a}"] for a in "xyz"], 1)
    return np.vstack([f[:1], f[:-1]])


def estimate_error(c, t0, t1):
    """RMS error x/y/z [N] of est.force over [t0, t1] and the mean estimate and truth there."""
    import numpy as np
    if c is None or "tm.est.force.x" not in c:
        return None
    t = c["time"]
    m = (t >= t0) & (t <= t1)
    if not m.any():
        return None
    est = np.stack([c[f"tm.est.force.{a}"] for a in "xyz"], 1)[m]
    tru = external(c)[m]
    return dict(rms=np.sqrt(((est - tru) ** 2).mean(0)), est=est.mean(0), true=tru.mean(0))


def contact_gap(c, t0, t1):
    """RMS x/y/z [N] over [t0, t1] of the QP's planned contact forces summed over the feet minus the
    true ones (both act over [t_k, t_k+1) in row k): what (16) with planned contacts reads as a push."""
    import numpy as np
    if c is None:
        return None
    frames = sorted({k.split(".")[2] for k in c if k.startswith("tm.fc.") and k.endswith(".x")})
    bodies = sorted({k.split(".")[1] for k in c if k.startswith("contact.") and k.endswith(".force.x")})
    if not frames or not bodies:
        return None
    t = c["time"]
    m = (t >= t0) & (t <= t1)
    planned = sum(np.stack([c[f"tm.fc.{f}.{a}"] for a in "xyz"], 1) for f in frames)
    true = sum(np.stack([c[f"contact.{b}.force.{a}"] for a in "xyz"], 1) for b in bodies)
    return np.sqrt(((planned - true)[m] ** 2).mean(0))


def tilt_deg(c, foot, k):
    qx, qy = c[f"contact.{foot}.quat.x"][k], c[f"contact.{foot}.quat.y"][k]
    return math.degrees(2 * math.asin(min(1.0, math.hypot(qx, qy))))


def foot_tilt(c, t0, t1):
    """Over [t0, t1], for a foot carrying at least half the robot's weight: the largest tilt [deg] and
    the first time it passes 5 deg (NaN if never)."""
    import numpy as np
    t = c["time"]
    feet = sorted({k.split(".")[1] for k in c if k.startswith("contact.") and k.endswith(".force.z")})
    weight = float(np.median(sum(c[f"contact.{f}.force.z"] for f in feet)[t > 2.0]))
    most, first = 0.0, float("inf")
    for foot in feet:
        tilt = np.degrees(2 * np.arcsin(np.minimum(1.0, np.hypot(c[f"contact.{foot}.quat.x"], c[f"contact.{foot}.quat.y"]))))
        m = (t >= t0) & (t <= t1) & (c[f"contact.{foot}.force.z"] >= 0.5 * weight)
        if m.any():
            most = max(most, float(tilt[m].max()))
            past = np.where(m & (tilt > 5.0))[0]
            if len(past):
                first = min(first, float(t[past[0]]))
    return most, (first if first < float("inf") else float("nan"))


def what_ended(c, s, unpushed):
    """How a failed walk went, from its log: the largest tilt of a foot bearing the weight in the push
    window (against the unpushed walk's), the worst stance slip, the host's torque clamps."""
    if c is None or s is None:
        return "no log"
    end = s["end_time"] if s.get("end_time") is not None else c["time"][-1]
    most, first = foot_tilt(c, 6.5, end)
    ref = foot_tilt(unpushed, 2.5, 13.0)[0] if unpushed is not None else float("nan")
    w = s.get("walking", {})
    return (f"weight-bearing foot past 5 deg at {num(first, '{:.2f}')} s, {most:.0f} deg at most (unpushed walk: "
            f"{ref:.1f} deg at most), slip {num(1000 * (w.get('slip_max') or math.nan), '{:.0f}')} mm, "
            f"{sum(s.get('clamps', {}).values())} torque clamps")


def gains_by_phase(c, joints):
    """Mean QP stiffness k_p^h over (double support, single support: stance leg, swing leg) of the
    given leg joints (without side prefix), and of the torso, in the walk (t >= 2.5 s)."""
    import numpy as np
    if c is None or "tm.walk.phase" not in c:
        return None
    t, phase = c["time"], c["tm.walk.phase"]
    walking = (t >= 2.5) & (phase >= 1) & (phase <= 3)
    ss = walking & (phase == 3)
    ds = walking & (phase != 3)
    left_swing = c.get("tm.walk.contact.leftCOP_Frame", np.ones_like(t)) < 0.5
    def kp(side, j):
        return c.get(f"tm.gain.kp_h.{side}{j}")
    out = {}
    for j in joints:
        l, r = kp("left", j), kp("right", j)
        if l is None or r is None:
            continue
        stance = np.where(left_swing, r, l)
        swing = np.where(left_swing, l, r)
        out[j] = (float(np.mean(0.5 * (l + r)[ds])) if ds.any() else math.nan,
                  float(np.mean(stance[ss])) if ss.any() else math.nan,
                  float(np.mean(swing[ss])) if ss.any() else math.nan)
    torso = [c[k] for k in c if k.startswith("tm.gain.kp_h.torso")]
    if torso:
        m = np.mean(torso, 0)
        out["torso"] = (float(m[ds].mean()), float(m[ss].mean()), float(m[ss].mean()))
    return out


# ---- the page ----------------------------------------------------------------------------------

def report(runs, out_md, results_md):
    L = []
    w = L.append
    have = [k for k in SETTINGS if os.path.isdir(os.path.join(runs, k))]
    s = {k: {r: summary(os.path.join(runs, k, r)) for r in ("walk", "push-neg100", "push-pos100")} for k in have}
    w(SECTION)
    w("")
    w("Generated by `scripts/results_walking` (its text is docs/results_walking.md; do not edit by hand). "
      "Valkyrie walks five steps of 0.2 m forward and squares up: six swings L R L R L R from 2.5 s "
      "(`scenarios/valkyrie_walk.yaml`, docs/locomotion.md). The push is a constant force at the pelvis origin "
      "in the world frame during [6.5, 8.5) s (`scenarios/valkyrie_walk_push.yaml`): the robot heads along "
      "world x, so a force along world -y pushes it to its right (a push from its left). The paper gives "
      "neither sign nor frame; the window covers the second right swing ([6.775, 7.525] s) and the start of "
      "the third left one ([7.975, 8.725] s). A walk *walks* (is completed) when it reaches the final stance "
      "without a fall, every foot within 2 cm of its footstep, stance slip <= 1 cm and the final CoM within "
      "3 cm of its reference, judged from the true feet and CoM of the simulation (docs/cli.md \"walking\"). "
      "IAE is the CoM error integrated over the walk against the controller's own CoM reference (with "
      "`push_lean` that reference leans into the push). Every setting runs `robots/valkyrie/wblc.yaml` "
      "underneath; the settings (docs/adaptation.md):")
    w("")
    for k in have:
        w(f"- `{k}`: {SETTINGS[k]}")
    w("")
    w("| setting | no push | 100 N from the left (world -y) | 100 N from the right (world +y) |")
    w("|---|---|---|---|")
    w("| paper (4.3.2) | walks | fixed falls, adaptive walks | (side not given) |")
    for k in have:
        if k in ESTIMATE_ONLY:
            continue
        w(f"| `{k}` | {cell(s[k]['walk'])} | {cell(s[k]['push-neg100'])} | {cell(s[k]['push-pos100'])} |")
    w("")
    iae = {k: (s[k]["walk"] or {}).get("walking", {}).get("com_iae") for k in have}
    if iae.get("fixed") is not None:
        better = [k for k in have if k not in ESTIMATE_ONLY and k != "fixed" and iae.get(k) is not None
                  and iae[k] <= iae["fixed"]]
        w(f"Without a push the fixed controller's IAE is {num(iae['fixed'], '{:.4f}')} m s; at or below it: "
          + (", ".join(f"`{k}` ({num(iae[k], '{:.4f}')})" for k in better) if better else "none") + ".")
        w("")

    # The estimate against the world's truth.
    w("**The estimate F^ against the world's truth** (the true push and harness forces are in the log; "
      f"the unpushed walk over [2.5, 13] s; the 100 N push over [{PUSH_WINDOW[0]}, {PUSH_WINDOW[1]}] s, "
      "inside the window and before any fall; Draco2 standing with the -12 N push of "
      "`scenarios/draco2_push_stand.yaml` over [10.5, 15] s). The paper reports about 72 % of the push. With the "
      "velocity difference the whole error of the planned-contact estimate is the gap between the QP's planned "
      "and the world's contact forces (the third column); eq. (15) as printed adds twice the CoM acceleration:")
    w("")
    w("| estimate | unpushed walk: RMS error x / y / z [N] | same walk: planned minus true contact force, RMS x / y / z [N] | 100 N from -y: mean f^_y [% of the push] | Draco2 -12 N standing: mean f^_y [%] |")
    w("|---|---|---|---|---|")
    draco = {"adaptive_eq15": "paper", "adaptive": "planned", "adaptive_dynamics": "dynamics"}
    for k in ("adaptive_eq15", "adaptive", "adaptive_dynamics", "lean"):
        if k not in have:
            continue
        c0 = load(os.path.join(runs, k, "walk"))
        e0 = estimate_error(c0, 2.5, 13.0)
        gap = contact_gap(c0, 2.5, 13.0)
        e1 = estimate_error(load(os.path.join(runs, k, "push-neg100")), *PUSH_WINDOW)
        e2 = estimate_error(load(os.path.join(runs, "draco2", draco[k])), 10.5, 15.0) if k in draco else None
        a = " / ".join(num(x, "{:.1f}") for x in e0["rms"]) if e0 else "n/a"
        b = num(100 * e1["est"][1] / e1["true"][1], "{:.1f}") if e1 and e1["true"][1] else "n/a"
        c = num(100 * e2["est"][1] / e2["true"][1], "{:.1f}") if e2 and e2["true"][1] else "n/a"
        g = " / ".join(num(x, "{:.1f}") for x in gap) if gap is not None else "n/a"
        w(f"| `{k}` | {a} | {g} | {b} | {c} |")
    w("")

    # Thresholds beside the physical bound.
    bn = {side: bound(runs, side) for side in ("neg", "pos")}
    th = {k: {side: threshold(os.path.join(runs, k, "threshold-" + side)) for side in ("neg", "pos")} for k in have}
    if any(v for t in th.values() for v in t.values()):
        w(f"**Largest survived walking push** (`pushbench threshold ... --survive walk`, bisection to 2.5 N in "
          "(0, 300] N, single runs), beside the bound of the linear inverted pendulum with the same footsteps "
          "and timing (`pushbench bound`, causal: the push known from its start, docs/locomotion.md \"The LIP bound\")"
          + (f": {num(bn['neg'], '{:.0f}')} N from -y, {num(bn['pos'], '{:.0f}')} N from +y" if bn["neg"] else
             ": not computed by this build") + ":")
        w("")
        w("| setting | from -y: survived / fell [N] | of the bound | from +y: survived / fell [N] | of the bound |")
        w("|---|---|---|---|---|")
        for k in have:
            cols = []
            for side in ("neg", "pos"):
                t = th[k][side]
                if t is None:
                    cols += ["not searched", ""]
                    continue
                txt = f"{num(t['survived'], '{:.4g}')} / {num(t['fell'], '{:.4g}')}" + ("" if t["monotonic"] else " (not monotonic)")
                frac = f"{100 * t['survived'] / bn[side]:.0f} %" if bn[side] else "n/a"
                cols += [txt, frac]
            if any(c != "not searched" and c for c in cols):
                w(f"| `{k}` | " + " | ".join(cols) + " |")
        w("")

    # What ends the failed walks.
    failed = [(k, r) for k in have if k not in ESTIMATE_ONLY for r in ("push-neg100", "push-pos100")
              if s[k][r] is not None and not survived(s[k][r])]
    if failed:
        w("**What ends the failed 100 N walks** (from the logs: a foot that carries the robot rolls onto "
          "an edge of its sole, then slips):")
        w("")
        w("| setting | push | outcome | first sign |")
        w("|---|---|---|---|")
        for k, r in failed:
            w(f"| `{k}` | {'-y' if r == 'push-neg100' else '+y'} | {cell(s[k][r]).split(';')[0]} | "
              f"{what_ended(load(os.path.join(runs, k, r)), s[k][r], load(os.path.join(runs, k, 'walk')))} |")
        w("")

    # Variants.
    vdir = os.path.join(runs, "variants")
    vs = sorted((int(d) for d in os.listdir(vdir) if d.isdigit()), key=int) if os.path.isdir(vdir) else []
    if vs:
        w("**Pushes in no shipped scenario** (`valkyrie_walk_push.yaml` with other windows, directions, links, "
          "an impact, a lower friction; single runs):")
        w("")
        w("| variant | `fixed` | `lean` |")
        w("|---|---|---|")
        for i in vs:
            name = open(os.path.join(vdir, str(i), "name.txt")).read().strip()
            w(f"| {name} | {cell(summary(os.path.join(vdir, str(i), 'fixed')))} | {cell(summary(os.path.join(vdir, str(i), 'lean')))} |")
        w("")

    # Gains by phase.
    legs = ["HipRoll", "HipPitch", "KneePitch", "AnkleRoll"]
    table = []
    for k in ("adaptive", "lean"):
        for r, name in (("walk", "no push"), ("push-neg100", "100 N from -y")):
            g = gains_by_phase(load(os.path.join(runs, k, r)), legs) if k in have else None
            if g:
                table.append((k, name, g))
    if table:
        w("**QP stiffness k_p^h while walking** (nominal 150 on every joint; mean over double support, and "
          "over single support for the stance and the swing leg, walk from 2.5 s to the end or the fall):")
        w("")
        w("| setting | run | joint | double support | single support, stance leg | single support, swing leg |")
        w("|---|---|---|---|---|---|")
        for k, name, g in table:
            for j, (ds, st, sw) in g.items():
                w(f"| `{k}` | {name} | {j} | {num(ds, '{:.0f}')} | {num(st, '{:.0f}')} | {num(sw, '{:.0f}')} |")
        w("")

    neg_f, neg_a = survived(s.get("fixed", {}).get("push-neg100")), survived(s.get("adaptive", {}).get("push-neg100"))
    w("**Against the paper.** At 100 N from the left the paper's fixed controller falls and its adaptive one "
      f"walks. Here the fixed controller {'walks' if neg_f else 'does not complete the walk'}, the paper's "
      f"adaptive controller {'walks' if neg_a else 'does not complete the walk'}"
      + ("" if "lean" not in s else
         f", and the adaptive controller with a correct estimate and the lean {'walks' if survived(s['lean']['push-neg100']) else 'does not complete the walk'}"
         f" (from +y: {'walks' if survived(s['lean']['push-pos100']) else 'does not complete the walk'})")
      + ". The paper's law changes the gains, not the motion the plan asks for: a constant 100 N on the "
      "136 kg robot needs its CoP about 7 cm from the sole centre to hold the planned CoM (F h / (m g)), "
      "nearly the 8 cm half-width, so no gain setting holds it in single support; leaning the plan into "
      "the push puts the CoP back on the VRPs.")
    lost = [open(os.path.join(vdir, str(i), "name.txt")).read().strip() for i in vs
            if not survived(summary(os.path.join(vdir, str(i), "lean")))]
    if lost:
        w("The lean does not carry every push: it fails " + "; ".join(lost) + ". Its weak point is a push "
          "that stops during single support while the plan leans outward over the stance foot (away from the "
          "swing foot): the leaned CoM, about b^2 f/m beyond the sole centre, must then be caught by that "
          "sole alone, with its CoP at the outer edge, and the sole rolls. The bound of the lean by the stance "
          "sole (`walking.lean_margin`, docs/locomotion.md \"Lean\") is what lets the push from +y, which ends "
          "in such a swing, complete the walk; it does not save a push that ends earlier in the walk.")
    w("")

    text = "\n".join(L).rstrip() + "\n"
    with open(out_md, "w") as fh:
        fh.write(text)
    # Splice into results.md: replace the section, or put it before the hand-written reading.
    doc = open(results_md).read()
    start = doc.find(SECTION)
    if start >= 0:
        end = doc.find("\n## ", start + len(SECTION))
        doc = doc[:start] + text + ("\n" + doc[end + 1:] if end >= 0 else "")
    else:
        at = doc.find("## Reading")
        doc = doc[:at] + text + "\n" + doc[at:] if at >= 0 else doc.rstrip() + "\n\n" + text
    with open(results_md, "w") as fh:
        fh.write(doc)


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--walks":
        sys.exit(0 if survived(summary(sys.argv[2])) else 1)
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    report(*sys.argv[1:])


if __name__ == "__main__":
    main()
