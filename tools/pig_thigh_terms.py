#!/usr/bin/env python3
"""What Plug-in Gait's own hip moment adds for the thigh, from the lab's own joint forces
(issue 27; docs/clinical_c3d.md, "The hip's gap on eight labs, taken apart").

usage: tools/pig_thigh_terms.py [--write FILE] FILE.c3d...
       tools/pig_thigh_terms.py --check   (the shipped Plug-in Gait trial; ctest pig_thigh_terms)

Standard library only, outside the product: no response of ours is used. A Nexus Plug-in Gait
export carries, beside its moments, each joint's force (RKneeForce, RHipForce: N/kg, the force on
the distal segment from the proximal, in the distal segment's axes) and the segment axis points
(RTIO/A/L/P, RFEO/A/L/P). The thigh's balance about the hip in the walking plane (forward, up;
counter-clockwise +; the lab's knee and hip resolved about the lateral axis as
tools/pig_axis_check.py does, extensor + as Plug-in Gait's X), per kilogram of body mass:

    hip_ext = -knee_ext - (knee - hip) x F_knee - T,   T = (I/M) alpha + (com - hip) x (m/M)(a_com - g)

so T = -(hip_ext + knee_ext + (knee - hip) x F_knee), with the file's own RFEO and RFEP, is what
the lab's hip adds for the thigh alone. Per leg, over the frames where the file's
GroundReactionForce loads that foot and every value is recorded, it prints RMS (N m/kg): T; T
less the thigh's term with Dempster's segment (mass 0.100, COM 0.433 of RFEP->RFEO from the hip,
radius of gyration 0.323 about the COM) and with the proximal radius 0.540 read about the COM,
the points low-passed at LOWPASS_HZ; the least-squares fit of T on the COM's term (its scale) and
on alpha (I/M, m^2) and what it leaves; the thigh's mass, the slope of (F_hip - F_knee) vertical
on (a_com - g) vertical (Dempster 0.100). The forces' axes (which signed component lies along A,
L, P) are found from the data: the knee's against minus the file's GroundReactionForce, the hip's
against the knee's plus the thigh's weight (their RMS misfit, N/kg, in the last column).
`leg` also gives, per frame, the lab's hip with the thigh's inertia put back to Dempster's about
the COM (tools/hip_processing_candidates.py).
"""
import itertools
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pig_axis_check as pig  # noqa: E402
from osim_ankle_check import lowpass  # noqa: E402
from replace_between_markers import replace_between_markers  # noqa: E402

LOWPASS_HZ = 15.0
G = 9.81
# Dempster via Winter, as Plug-in Gait tabulates them: mass fraction, COM from the proximal joint,
# radius of gyration about the COM and about the proximal joint (fractions of the length)
THIGH = (0.100, 0.433, 0.323, 0.540)


def segment_axes(pts, side, seg, f):
    """The segment's unit axes (A, L, P) at frame f from its O/A/L/P points, or None."""
    q = [pts[side + seg + n][f] for n in ("O", "A", "L", "P")]
    if None in q:
        return None
    o, a, l, p_ = q
    ez = pig.unit(pig.sub(p_, o))
    ly = pig.sub(l, o)
    ey = pig.unit(pig.sub(ly, pig.mul(ez, pig.dot(ly, ez))))
    ax = pig.sub(pig.sub(a, o), pig.mul(ez, pig.dot(pig.sub(a, o), ez)))
    return pig.unit(pig.sub(ax, pig.mul(ey, pig.dot(ax, ey)))), ey, ez


def signed_maps():
    """Every signed permutation: component i of the file's vector lies along axis perm[i]."""
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1, -1), repeat=3):
            yield perm, signs


def to_lab(v, axes, m):
    perm, signs = m
    out = [0.0, 0.0, 0.0]
    for i in range(3):
        out = pig.add(out, pig.mul(axes[perm[i]], signs[i] * v[i]))
    return out


def best_map(pairs):
    """The signed permutation taking the file's components (in the segment's axes) nearest the
    target vectors in the lab (pairs of (components, axes, target)), and its RMS."""
    def cost(m):
        return math.sqrt(sum(pig.dot(d, d) for d in (pig.sub(to_lab(v, ax, m), t)
                                                     for v, ax, t in pairs)) / len(pairs))
    return min(((cost(m), m) for m in signed_maps()), key=lambda x: x[0])


def progression(pts, side):
    """The walking direction (unit, horizontal lab axis) from the hip's travel over the trial."""
    hip = [v for v in pts[side + "FEP"] if v is not None]
    d = pig.sub(hip[-1], hip[0])
    ax = 0 if abs(d[0]) >= abs(d[1]) else 1
    fwd = [0.0, 0.0, 0.0]
    fwd[ax] = 1.0 if d[ax] > 0 else -1.0
    return fwd


def smoothed(series, dt):
    """Each coordinate low-passed over the run of frames it is recorded in (None elsewhere)."""
    idx = [i for i, v in enumerate(series) if v is not None]
    lo, hi = idx[0], idx[-1]
    if any(series[i] is None for i in range(lo, hi + 1)):
        raise SystemExit("a gap inside a segment point's run: not handled here")
    cols = [lowpass([series[i][k] for i in range(lo, hi + 1)], dt, LOWPASS_HZ) for k in range(2)]
    out = [None] * len(series)
    for j, i in enumerate(range(lo, hi + 1)):
        out[i] = (cols[0][j], cols[1][j])
    return out


def second_diff(s, f, dt):
    if f < 1 or f + 1 >= len(s) or None in (s[f - 1], s[f], s[f + 1]):
        return None
    return [(s[f + 1][k] - 2 * s[f][k] + s[f - 1][k]) / dt ** 2 for k in range(2)]


def cross2(r, f):
    return r[0] * f[1] - r[1] * f[0]


def thigh_kinematics(c, side, sag, dt):
    """Per frame: the hip, the COM (sagittal, m), the COM's acceleration, the angular one."""
    hip = smoothed([sag(v) if v else None for v in c["points"][side + "FEP"]], dt)
    knee = smoothed([sag(v) if v else None for v in c["points"][side + "FEO"]], dt)
    frac = THIGH[1]
    com = [None if p is None or d is None else (p[0] + frac * (d[0] - p[0]), p[1] + frac * (d[1] - p[1]))
           for p, d in zip(hip, knee)]
    ang, prev = [], None
    for p, d in zip(hip, knee):
        if p is None or d is None:
            ang.append(None)
            continue
        a = math.atan2(p[1] - d[1], p[0] - d[0])
        while prev is not None and a - prev > math.pi:
            a -= 2 * math.pi
        while prev is not None and a - prev < -math.pi:
            a += 2 * math.pi
        ang.append((a, 0.0))
        prev = a
    length = [None if p is None or d is None else math.hypot(p[0] - d[0], p[1] - d[1])
              for p, d in zip(hip, knee)]
    return dict(hip=hip, com=com, length=length,
                acc=[second_diff(com, f, dt) for f in range(len(com))],
                alpha=[(lambda v: v and v[0])(second_diff(ang, f, dt)) for f in range(len(ang))])


def fit2(x1, x2, y):
    """Least squares y = b1 x1 + b2 x2."""
    s11, s22 = sum(a * a for a in x1), sum(b * b for b in x2)
    s12 = sum(a * b for a, b in zip(x1, x2))
    s1y, s2y = sum(a * v for a, v in zip(x1, y)), sum(b * v for b, v in zip(x2, y))
    det = s11 * s22 - s12 * s12
    return (s1y * s22 - s2y * s12) / det, (s2y * s11 - s1y * s12) / det


def slope(x, y):
    mx, my = sum(x) / len(x), sum(y) / len(y)
    den = sum((a - mx) ** 2 for a in x)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / den


def lab_moments(pts, S, f, lateral, right):
    """The lab's knee and hip about `lateral`, extensor + (Plug-in Gait's X sign)."""
    q = lambda seg: [pts[S + seg + n][f] for n in ("O", "A", "L", "P")]
    return (pig.lateral_resolved(pts[S + "KneeMoment"][f], *q("TI"), lateral, True, right),
            pig.lateral_resolved(pts[S + "HipMoment"][f], *q("FE"), lateral, False, right))


NEEDS = ("KneeForce", "HipForce", "KneeMoment", "HipMoment", "GroundReactionForce",
         "FEO", "FEA", "FEL", "FEP", "TIO", "TIA", "TIL", "TIP")


def stance_frames(c, S, kin):
    """The frames the file's GroundReactionForce loads this foot, with every value recorded."""
    pts, out = c["points"], []
    for f in range(len(pts[S + "FEP"])):
        g = pts[S + "GroundReactionForce"][f]
        if g is None or g[2] * 1e3 < 2.0:
            continue
        if any(pts[S + n][f] is None for n in NEEDS) or kin["acc"][f] is None or kin["alpha"][f] is None:
            continue
        out.append(f)
    return out


def leg(c, side):
    """Per leg: the lab's thigh term against Dempster's, the fitted inertia, the thigh's mass
    from the lab's forces, and per frame the lab's hip with the thigh's inertia put back to
    Dempster's about the COM (`lab_hip_dempster`, N m/kg)."""
    S, pts = side[0].upper(), c["points"]
    if any(S + n not in pts for n in NEEDS):
        return None
    dt = 1.0 / c["rate"]
    fwd = progression(pts, S)
    lateral = pig.cross(fwd, [0.0, 0.0, 1.0])
    sag = lambda v: (pig.dot(v, fwd), v[2])
    kin = thigh_kinematics(c, S, sag, dt)
    frames = stance_frames(c, S, kin)
    if len(frames) < 10:
        return None
    force = lambda f, name: [x * 1e3 for x in pts[S + name][f]]
    ti = {f: segment_axes(pts, S, "TI", f) for f in frames}
    fe = {f: segment_axes(pts, S, "FE", f) for f in frames}
    fit_k, map_k = best_map([(force(f, "KneeForce"), ti[f],
                              [-x * 1e3 for x in pts[S + "GroundReactionForce"][f]]) for f in frames])
    knee_force = {f: to_lab(force(f, "KneeForce"), ti[f], map_k) for f in frames}
    # the thigh's balance: F_hip - F_knee = m (a - g), g = (0, 0, -9.81)
    fit_h, map_h = best_map([(force(f, "HipForce"), fe[f],
                              pig.add(knee_force[f], [0.0, 0.0, THIGH[0] * G])) for f in frames])
    m, _, k_com, k_prox = THIGH
    Y, com_term, alpha, dfz, az = [], [], [], [], []
    lab = {f: lab_moments(pts, S, f, lateral, side == "right") for f in frames}
    for f in frames:
        r = pig.sub(pts[S + "FEO"][f], pts[S + "FEP"][f])
        kn, hp = lab[f]
        Y.append(-(hp + kn + cross2(sag(r), sag(knee_force[f]))))
        rc = (kin["com"][f][0] - kin["hip"][f][0], kin["com"][f][1] - kin["hip"][f][1])
        com_term.append(m * cross2(rc, (kin["acc"][f][0], kin["acc"][f][1] + G)))
        alpha.append(kin["alpha"][f])
        dfz.append(to_lab(force(f, "HipForce"), fe[f], map_h)[2] - knee_force[f][2])
        az.append(kin["acc"][f][1] + G)
    length = sum(kin["length"][f] for f in frames) / len(frames)
    i_com, i_prox = m * (k_com * length) ** 2, m * (k_prox * length) ** 2
    scale, inertia = fit2(com_term, alpha, Y)
    less = lambda i: pig.rms([y - ct - i * al for y, ct, al in zip(Y, com_term, alpha)])
    return dict(n=len(frames), Y=pig.rms(Y), less_com=less(i_com), less_prox=less(i_prox),
                scale=scale, inertia=inertia, i_com=i_com, i_prox=i_prox,
                less_fit=pig.rms([y - scale * ct - inertia * al for y, ct, al in zip(Y, com_term, alpha)]),
                thigh_mass=slope(az, dfz), force_fit=(fit_k, fit_h),
                lab_hip_dempster={f: lab[f][1] + (i_prox - i_com) * al for f, al in zip(frames, alpha)},
                lab_hip={f: lab[f][1] for f in frames})


HEADER = ("| trial, leg (frames) | the lab's thigh term T | T − Dempster's (radius 0.323 about "
          "the COM) | T − the proximal radius 0.540 about the COM | fit of T: the COM term's scale, "
          "I/M (10⁻³ m²) | Dempster's / the proximal radius' I/M (10⁻³ m²) | T − fit | the thigh's "
          "mass from the lab's forces (of the body's) | the forces' axes: knee, hip (N/kg) |\n"
          "|---|---|---|---|---|---|---|---|---|")


def row(name, side, r):
    return ("| %s, %s (%d) | %.3f | %.3f | %.3f | %.2f, %.2f | %.2f / %.2f | %.3f | %.3f | "
            "%.2f, %.2f |" % (name, side, r["n"], r["Y"], r["less_com"], r["less_prox"],
                              r["scale"], r["inertia"] * 1e3, r["i_com"] * 1e3, r["i_prox"] * 1e3,
                              r["less_fit"], r["thigh_mass"], r["force_fit"][0], r["force_fit"][1]))


def trial_name(path):
    """The lab's folder (C3D-parser's) or the set's, and the file's name."""
    parts = path.split(os.sep)
    lab = parts[-3] if parts[-2] == "dynamic" else parts[-2]
    return lab + " " + os.path.splitext(parts[-1])[0]


def emit(lines, out, marker):
    """The table's lines between `marker`'s markers in the file `out`, or on stdout."""
    text = "\n".join(lines) + "\n"
    if out:
        replace_between_markers(out, marker, text)
    else:
        sys.stdout.write(text)


SHIPPED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "c3d",
                       "btk_pig_motion3_ff.c3d")


def check():
    """On the shipped trial's two legs: the thigh's mass from the lab's forces is Dempster's, the
    COM term's scale 1, and the lab's thigh term is the proximal radius read about the COM
    (within 0.01 N m/kg, its fitted inertia within 10 %), not Dempster's about the COM."""
    c, faults = pig.read_c3d(SHIPPED), []
    for side in ("right", "left"):
        r = leg(c, side)
        if r is None:
            faults.append(side + ": no stance frames with the lab's forces")
            continue
        tests = [(abs(r["thigh_mass"] - THIGH[0]) < 0.005, "thigh mass %.3f" % r["thigh_mass"]),
                 (abs(r["scale"] - 1) < 0.1, "COM term's scale %.2f" % r["scale"]),
                 (abs(r["inertia"] / r["i_prox"] - 1) < 0.1,
                  "I/M %.5f against %.5f" % (r["inertia"], r["i_prox"])),
                 (r["less_prox"] < 0.01, "T - proximal radius %.3f" % r["less_prox"]),
                 (r["less_com"] > 3 * r["less_prox"], "T - Dempster's %.3f" % r["less_com"])]
        faults += ["%s: %s" % (side, what) for ok, what in tests if not ok]
    print("\n".join(faults) or "pig_thigh_terms: the shipped trial's thigh as expected")
    return 1 if faults else 0


def main():
    args = sys.argv[1:]
    if args == ["--check"]:
        sys.exit(check())
    out = None
    if args[:1] == ["--write"]:
        out, args = args[1], args[2:]
    lines = [HEADER]
    for path in args:
        c = pig.read_c3d(path)
        for side in ("right", "left"):
            r = leg(c, side)
            if r:
                lines.append(row(trial_name(path), side, r))
    emit(lines, out, "pig_thigh_terms")


if __name__ == "__main__":
    main()
