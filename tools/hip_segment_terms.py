#!/usr/bin/env python3
"""Issue 30's hip with a trial's own lengths, taken apart outside the product
(docs/subject_model.md, "Why the own lengths lose at the hip").

usage: tools/hip_segment_terms.py BUILD_DIR [--write] FILE.c3d:STRIDE...
       tools/hip_segment_terms.py BUILD_DIR --candidates [--write] FILE.c3d:STRIDE...
       tools/hip_segment_terms.py BUILD_DIR --check   (the shipped trial; ctest hip_segment_terms)

--candidates: the error every chain shares against the lab, one reading at a time
(tools/hip_gap_candidates.py; docs/subject_model.md, "The hip's shared error against Plug-in
Gait"; --write: between its hip_gap_candidates markers), kinematics at 6 and 30 Hz, plates raw.
The table below (without --candidates) reads each frame's plate as the mean of its analog samples,
half a frame after the frame's own sample that Nexus and the product take; kept so, as the
figures it wrote were read.

Standard library only. The C3D is read here (tools/pig_axis_check.py's reader and plates), and the
planar bottom-up hip moment is computed three ways on the same plate force and CoP (the plate's
own, about the file's hip centre RFEP/LFEP, projected on the walking plane) and the same segment
parameters (Winter's fractions of the mass, the COM 0.433 of the thigh and shank from their
proximal end, the foot's half-way from ankle to TOE, radii of gyration 0.323 / 0.302 / 0.475:
Dempster's via Winter, which Plug-in Gait uses), differing only in where the segments are:
  - file: at the file's own joint centres (FEP, FEO, TIO, TOE) per frame, as the lab's are;
  - own, height: rigid thigh and shank of that leg's median sagittal centre distances (the
    product's `recording` lengths) or of the height's, hung from the file's hip along the
    centres' sagittal directions, as the product's chain does (core/foot_positions).
Positions are low-passed at 6 Hz (the kinematics' cutoff) and differentiated twice; the plates'
Fx, Fy and Fy x CoP too, and each trial again with both raw (the product asked for raw plates,
`options.plate_filter_cutoff_hz: "none"`, as the labs take them).
On the samples the product solved bottom-up from a plate where the lab has a moment (about our
lateral axis), it prints a markdown row per leg (--write: between docs/subject_model.md's
hip_segment_terms markers), N m/kg RMS: each way against the lab; the product's own and
height's against the lab; the product's own - height difference, and how far it is from this
script's (own as the product places the plate: below; the check that the script is the product's
model); the rigid chains' ankle misplacement against the file's centres; the segment terms (the hip
moment less the plate's) of own and height against the file's; the stretch's lever; and the
least-squares slope on the plate's fore-aft force (N m/kg per N/kg, in cm) of the file's centres'
hip - the lab's and of the height's hip - the file's centres' (where they are opposite, the
height's error cancels part of one that is in neither chain).
The stretch's lever: with `recording` lengths the product places the plate's CoP relative to the
ankle stretched as the markers are (core/foot_positions: the file's ankle); until the sixth
session its chain's knee and hip were the rigid links' (the stretch moved accelerations only),
and the column is what that cost at the hip (the CoP shifted by the rigid ankle's offset from the
file's). Now the chain's own positions stretch (core/chain_stretch) with the markers, to the
file's centres, so the product's own is modelled here by the file's centres.
A sample whose plate force here differs from the product's by more than 5 %
of body weight (two feet on one plate, another plate) is left out and counted.
"""
import base64
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pig_axis_check as pig  # noqa: E402
from osim_ankle_check import lowpass  # noqa: E402

CUTOFF_HZ = 6.0
FRACTIONS = {"foot": (0.0145, 0.475), "shank": (0.0465, 0.302), "thigh": (0.100, 0.323)}


def respond(build, path, stride, mode, raw):
    opts = {"segment_lengths": mode, "fit": {"method": "none"}, "processing": "default"}
    if raw:
        opts["plate_filter_cutoff_hz"] = "none"
    data = base64.b64encode(open(path, "rb").read()).decode()
    req = {"kinematics": {"format": "c3d", "data_base64": data, "stride_index": stride},
           "grf": {"format": "c3d"}, "options": opts}
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(req, f)
    try:
        p = subprocess.run([os.path.join(build, "bin", "orthogait"), "analyze", f.name],
                           capture_output=True, text=True, timeout=300, check=True)
    finally:
        os.unlink(f.name)
    return json.loads(p.stdout)


def sagittal_of(r):
    ax = r["kinematics"]["lab_axes"].replace(",", "").split()  # "forward +Y up +Z"
    fi, fs = "XYZ".index(ax[1][1]), 1 if ax[1][0] == "+" else -1
    ui, us = "XYZ".index(ax[3][1]), 1 if ax[3][0] == "+" else -1
    return lambda v: (fs * v[fi], us * v[ui])


def filtered_points(c, names, sag, dt):
    """Each point's sagittal path over the file, gaps held, low-passed."""
    out = {}
    for n in names:
        held, last = [], next(p for p in c["points"][n] if p)
        for p in c["points"][n]:
            last = p or last
            held.append(sag(last))
        out[n] = [lowpass([p[k] for p in held], dt, CUTOFF_HZ) for k in (0, 1)]
    return out


def plate_series(c, sag, dt, raw):
    """Per plate, per frame: (Fx, Fy, Fy x CoP forward), sagittal, zero where unloaded."""
    out = []
    for pl in pig.plates(c):
        rows = []
        for f in range(len(next(iter(c["points"].values())))):
            v = pig.plate_at(c, pl, f, mean=True)  # this table's reading, as written
            if v is None:
                rows.append((0.0, 0.0, 0.0))
                continue
            (fx, fy), (px, _) = sag(v[0]), sag(v[1])
            rows.append((fx, fy, fy * px))
        cols = [[row[k] for row in rows] for k in range(3)]
        out.append(cols if raw else [lowpass(col, dt, CUTOFF_HZ) for col in cols])
    return out


def accel(series, f, dt):
    return tuple((s[f + 1] - 2 * s[f] + s[f - 1]) / dt ** 2 for s in series)


def angle_acc(a, b, f, dt):
    th = [math.atan2(b[1][g] - a[1][g], b[0][g] - a[0][g]) for g in (f - 1, f, f + 1)]
    wrap = lambda x: (x + math.pi) % (2 * math.pi) - math.pi
    return (wrap(th[2] - th[1]) - wrap(th[1] - th[0])) / dt ** 2


def hip_moment(mass, segs, cop, force):
    """Planar bottom-up from the CoP through foot, shank, thigh: the hip extensor moment (N m).
    segs: per segment (proximal, distal, COM, COM acceleration, angular acceleration, length)."""
    cross = lambda u, v: u[0] * v[1] - u[1] * v[0]
    load_point, load_f, load_m = cop, force, 0.0
    for name in ("foot", "shank", "thigh"):
        prox, _, com, acc, alpha, length = segs[name]
        frac, gyr = FRACTIONS[name]
        m = frac * mass
        fp = (m * acc[0] - load_f[0], m * (acc[1] + 9.81) - load_f[1])
        rd = (load_point[0] - com[0], load_point[1] - com[1])
        rp = (prox[0] - com[0], prox[1] - com[1])
        mp = m * (gyr * length) ** 2 * alpha - cross(rd, load_f) - load_m - cross(rp, fp)
        load_point, load_f, load_m = prox, (-fp[0], -fp[1]), -mp
    return load_m  # the thigh's reaction at the hip, turned to the moment on the pelvis


def segments(P, names, f, dt, lengths):
    """The three segments at frame f: at the file's centres (lengths None) or rigid ones hung
    from the file's hip along the centres' sagittal directions."""
    hip, knee, ankle, toe = (P[n] for n in names)
    if lengths is not None:
        knee, ankle = rigid(hip, knee, ankle, lengths)
    pt = lambda s, g: (s[0][g], s[1][g])
    at = lambda a, b, frac, g: tuple(a[k][g] + frac * (b[k][g] - a[k][g]) for k in (0, 1))
    lerp = lambda a, b, frac: [[a[k][g] + frac * (b[k][g] - a[k][g]) for g in (f - 1, f, f + 1)]
                               for k in (0, 1)]
    acc = lambda a, b, frac: accel(lerp(a, b, frac), 1, dt)
    out = {}
    for name, (p, d, frac) in {"foot": (ankle, toe, 0.5), "shank": (knee, ankle, 0.433),
                               "thigh": (hip, knee, 0.433)}.items():
        out[name] = (pt(p, f), pt(d, f), at(p, d, frac, f), acc(p, d, frac), angle_acc(p, d, f, dt),
                     math.dist(pt(p, f), pt(d, f)))
    return out


def rigid(hip, knee, ankle, lengths):
    """Knee and ankle paths of a rigid thigh and shank (lengths) on the centres' directions."""
    lt, ls = lengths
    k, a = [[], []], [[], []]
    for g in range(len(hip[0])):
        ut = (knee[0][g] - hip[0][g], knee[1][g] - hip[1][g])
        us = (ankle[0][g] - knee[0][g], ankle[1][g] - knee[1][g])
        nt, ns = math.hypot(*ut), math.hypot(*us)
        for i in (0, 1):
            k[i].append(hip[i][g] + lt * ut[i] / nt)
            a[i].append(k[i][g] + ls * us[i] / ns)
    return k, a


def leg_median(P, a, b, frames):
    d = sorted(math.dist((P[a][0][f], P[a][1][f]), (P[b][0][f], P[b][1][f])) for f in frames)
    return d[len(d) // 2]


def slope(x, y):
    """Least-squares slope of y on x (with an intercept): here m, N m/kg per N/kg of force."""
    mx, my = sum(x) / len(x), sum(y) / len(y)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)


def rms(xs):
    return math.sqrt(sum(x * x for x in xs) / len(xs)) if xs else float("nan")


def leg_report(c, P, plates, resp, side, dt, mass):
    S, s = side[0].upper(), side[0]
    names = [S + n for n in ("FEP", "FEO", "TIO", "TOE")]
    own, hgt = resp["recording"], resp["height"]
    frames_all = range(1, len(P[names[0]][0]) - 1)
    lengths = {"own": (leg_median(P, names[0], names[1], frames_all),
                       leg_median(P, names[1], names[2], frames_all)),
               "height": tuple(hgt["model"]["segment_lengths_m"][k]["height_scaled_m"]
                               for k in ("thigh", "shank"))}
    lab = own["reference"]["lab"]
    ref = lab.get("moments_about_lateral_axis_nm_per_kg", {}).get("hip_" + s) or \
        lab["moments_nm_per_kg"]["hip_" + s]
    ours = {m: resp[m]["moments"]["inverse_dynamics_nm_per_kg"]["hip_" + s] for m in resp}
    d = {k: [] for k in ("file", "own", "height", "p_own", "p_height", "p_diff", "f_diff", "lever",
                         "fx", "res_file", "h_minus_f", "seg_own",
                         "seg_height", "mis_own", "mis_height")}
    skipped = 0
    for k, t in enumerate(own["time_s"]):
        if own["moments"]["source"][side + "_leg"][k] != "measured_grf" or ref[k] is None:
            continue
        f = int(round((own["events"]["stride_start_s"] + t) * c["rate"] - (c["first"] - 1)))
        ank = (P[names[2]][0][f], P[names[2]][1][f])
        # the loaded plate whose CoP is nearest this leg's ankle
        best = min(plates,
                   key=lambda pl: abs(pl[2][f] / pl[1][f] - ank[0]) if pl[1][f] > 20 else 1e9)
        force, cop = (best[0][f], best[1][f]), (best[2][f] / max(best[1][f], 1e-9), 0.0)
        if abs(force[1] - own["grf"][side]["fy_n"][k]) > 0.05 * mass * 9.81:
            skipped += 1
            continue
        m, own_segs = {}, None
        for way, L in (("file", None), ("own", lengths["own"]), ("height", lengths["height"])):
            segs = segments(P, names, f, dt, L)
            own_segs = segs if way == "own" else own_segs
            m[way] = hip_moment(mass, segs, cop, force) / mass
            grf_only = hip_moment(0.0, segs, cop, force) / mass
            m[way + "_seg"] = m[way] - grf_only
            m[way + "_ankle"] = segs["foot"][0]
            d[way].append(m[way] - ref[k])
        # As the product places the plate: its CoP relative to the ankle stretched as the
        # recording's markers (core/foot_positions), which is the file's, on the chain's rigid one.
        shift = (m["own_ankle"][0] - m["file_ankle"][0], m["own_ankle"][1] - m["file_ankle"][1])
        placed = hip_moment(mass, own_segs, (cop[0] + shift[0], cop[1] + shift[1]), force) / mass
        d["lever"].append(placed - m["own"])
        for way in ("own", "height"):
            d["seg_" + way].append(m[way + "_seg"] - m["file_seg"])
            d["mis_" + way].append(math.dist(m[way + "_ankle"], m["file_ankle"]))
        d["p_own"].append(ours["recording"][k] - ref[k])
        d["p_height"].append(ours["height"][k] - ref[k])
        d["p_diff"].append(ours["recording"][k] - ours["height"][k])
        # The product's stretching chain holds its segments at the file's centres.
        d["f_diff"].append(d["p_diff"][-1] - (m["file"] - m["height"]))
        d["fx"].append(force[0] / mass)
        d["res_file"].append(m["file"] - ref[k])
        d["h_minus_f"].append(m["height"] - m["file"])
    return lengths, d, skipped


def figures(build, path, stride, raw):
    """Per leg with compared samples: the lengths, the sample counts and each RMS (dict)."""
    c = pig.read_c3d(path)
    resp = {m: respond(build, path, stride, m, raw) for m in ("recording", "height")}
    sag, dt = sagittal_of(resp["recording"]), 1.0 / c["rate"]
    legs = [l for l in ("right", "left") if l[0].upper() + "FEP" in c["points"]]
    P = filtered_points(c, [l[0].upper() + n for l in legs for n in ("FEP", "FEO", "TIO", "TOE")],
                        sag, dt)
    plates = plate_series(c, sag, dt, raw)
    mass = subject_mass(resp["recording"])
    out = {}
    for side in legs:
        L, d, skipped = leg_report(c, P, plates, resp, side, dt, mass)
        if d["file"]:
            out[side] = dict(lengths=L, n=len(d["file"]), skipped=skipped,
                             slope_file=slope(d["fx"], d["res_file"]),
                             slope_height=slope(d["fx"], d["h_minus_f"]),
                             **{k: rms(v) for k, v in d.items()})
    return out


def row(path, stride, side, raw, f):
    L = f["lengths"]
    return ("| %s, stride %d | %s | %s | %.3f / %.3f, %.3f / %.3f | %.0f / %.0f | %.3f / %.3f | "
            "%.3f | %.3f / %.3f / %.3f | %.3f / %.3f | %.3f, %.3f | %+.1f / %+.1f | %d (%d) |" % (
                os.path.basename(path), stride, side, "raw" if raw else "6 Hz", *L["own"],
                *L["height"], 1e3 * f["mis_own"], 1e3 * f["mis_height"], f["seg_own"],
                f["seg_height"], f["lever"], f["file"], f["own"], f["height"], f["p_own"],
                f["p_height"], f["p_diff"], f["f_diff"], 100 * f["slope_file"],
                100 * f["slope_height"], f["n"], f["skipped"]))


HEADER = ("| trial | leg | plates | thigh / shank (m): own, height | ankle misplaced against the "
          "file's (mm): own / height | segment terms against the file's centres': own / height | "
          "the stretch's lever (own) | hip - lab, this script: file's centres / own / height | "
          "hip - lab, the product: own / height | the product's own - height, and less this "
          "script's | slope on Fx (cm): file's centres - lab / height - file's centres | samples "
          "(left out) |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|")


def check(build):
    """The decomposition's premise on the shipped trial (ctest hip_segment_terms)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "c3d",
                        "btk_pig_motion3_ff.c3d")
    ok = True
    for side, f in figures(build, path, 1, False).items():
        tests = {
            # the own lengths hang the ankle where the file's centre is; the height's do not
            "own ankle within 1 cm": f["mis_own"] < 0.010,
            "height's ankle over 3 cm off": f["mis_height"] > 0.030,
            # the own chain's segment terms are the file's centres', the height's are further off
            "own segment terms nearer the file's": f["seg_own"] < 0.5 * f["seg_height"],
            # the file's own centres do no better at the hip than the own rigid chain
            "file's centres as own": abs(f["file"] - f["own"]) < 0.005,
            # this script is the product's model: it reproduces over half of its own - height
            "product's own - height reproduced": f["f_diff"] < 0.5 * f["p_diff"],
        }
        for name, good in tests.items():
            print("%s %s: %s" % (side, name, "ok" if good else "FAILED"), f)
            ok &= good
    import hip_gap_candidates as hg
    own, mean, prox, lab = (hg.READINGS[k] for k in (1, 0, 6, 7))
    for side, f in candidates(build, path, 1, 30.0).items():
        hip = lambda name: f[name][2]
        tests = {
            # the file's own force and CoP are the plate's at the frame's own analog sample
            "file's force is the frame's own sample": abs(hip(lab)[0] - hip(own)[0]) < 0.01,
            # the frame's analog mean is half a frame late against the lab
            "the analog mean is worse": hip(mean)[0] > hip(own)[0] + 0.03,
            # the lab's hip follows the proximal radii read as the COM's: closer, no slope on Fx
            "proximal radii closer": hip(prox)[0] < hip(own)[0] - 0.005,
            "proximal radii: no slope": abs(hip(prox)[1]) < 0.01 < hip(own)[1],
            "beta near 1": 0.5 < f["beta"][2] < 1.5,
        }
        for name, good in tests.items():
            print("%s %s: %s" % (side, name, "ok" if good else "FAILED"), f[own], f[prox], f["beta"])
            ok &= good
    return ok


def candidates(build, path, stride, cutoff_hz):
    """Per leg, the shared error's candidates (tools/hip_gap_candidates.py), plates raw."""
    import hip_gap_candidates as hg
    global CUTOFF_HZ
    CUTOFF_HZ = cutoff_hz
    c = pig.read_c3d(path)
    resp = respond(build, path, stride, "recording", True)
    sag, dt = sagittal_of(resp), 1.0 / c["rate"]
    ax = resp["kinematics"]["lab_axes"].replace(",", "").split()
    fwd = [0.0, 0.0, 0.0]
    fwd["XYZ".index(ax[1][1])] = 1.0 if ax[1][0] == "+" else -1.0
    lateral = pig.cross(fwd, [0.0, 0.0, 1.0])
    legs = [l for l in ("right", "left") if l[0].upper() + "FEP" in c["points"]]
    P = filtered_points(c, [l[0].upper() + n for l in legs for n in ("FEP", "FEO", "TIO", "TOE")],
                        sag, dt)
    mass = subject_mass(resp)
    out = {}
    for side in legs:
        got = hg.leg_candidates(c, P, pig.plates(c), resp, side, mass, sag, lateral, segments)
        if got:
            out[side] = got
    return out


CANDIDATE_COLUMNS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 9)
CANDIDATE_HEADER = (
    "| trial | leg | kinematics | hip - lab, RMS (N m/kg), slope on Fx (cm): the frame's analog "
    "samples' mean (this script's reading before) | the frame's own sample (Nexus's) | half a "
    "frame earlier | half a frame later | one frame earlier | one frame later | the frame's own, "
    "proximal radii as the COM's | the file's force and CoP | the file's force, the plate's CoP | "
    "no segments | knee - lab: the frame's own / proximal radii | ankle - lab: the same | "
    "beta: ankle / knee / hip | frames (left out) |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")


def candidate_rows(path, stride, cutoff_hz, legs):
    import hip_gap_candidates as hg
    cell = lambda f, name, j: "%.3f, %+.1f" % (f[name][j][0], 100 * f[name][j][1])
    rows = []
    for side, f in legs.items():
        own, prox = hg.READINGS[1], hg.READINGS[6]
        rows.append("| %s, stride %d | %s | %g Hz | %s | %s / %s | %s / %s | %s | %d (%d) |" % (
            os.path.basename(path), stride, side, cutoff_hz,
            " | ".join(cell(f, hg.READINGS[k], 2) for k in CANDIDATE_COLUMNS),
            cell(f, own, 1), cell(f, prox, 1), cell(f, own, 0), cell(f, prox, 0),
            " / ".join("%.2f" % b for b in f["beta"]), f["n"], f["skipped"]))
    return rows


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if "--check" in sys.argv:
        sys.exit(0 if check(args[0]) else 1)
    if "--candidates" in sys.argv:
        rows = [CANDIDATE_HEADER]
        for spec in args[1:]:
            path, stride = spec.rsplit(":", 1)
            for hz in (6.0, 30.0):
                rows += candidate_rows(path, int(stride), hz, candidates(args[0], path, int(stride), hz))
        text = "\n".join(rows)
        print(text)
        if "--write" in sys.argv:
            from replace_between_markers import replace_between_markers
            replace_between_markers(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                                  "docs", "subject_model.md"),
                                    "hip_gap_candidates", text)
        return
    build, specs = args[0], args[1:]
    rows = [HEADER]
    for spec in specs:
        path, stride = spec.rsplit(":", 1)
        for raw in (False, True):
            for side, f in figures(build, path, int(stride), raw).items():
                rows.append(row(path, int(stride), side, raw, f))
    text = "\n".join(rows)
    print(text)
    if "--write" in sys.argv:
        from replace_between_markers import replace_between_markers
        doc = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs",
                           "subject_model.md")
        replace_between_markers(doc, "hip_segment_terms", text)


def subject_mass(r):
    """The stated mass: the response's N m over N m/kg on any nonzero sample."""
    m = r["moments"]
    nm, per = m["inverse_dynamics"]["hip_r"], m["inverse_dynamics_nm_per_kg"]["hip_r"]
    return next(a / b for a, b in zip(nm, per) if b and abs(b) > 0.05)


if __name__ == "__main__":
    main()
