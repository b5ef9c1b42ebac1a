#!/usr/bin/python3
"""Writes data/corpus/*.csv, the validation corpus's strides, from fetched GitHub snapshots
(data/corpus/PROVENANCE.md says which commit, licence and file each comes from):

- leuven_cp_r1..r4, leuven_cp_l1..l3: a child with cerebral palsy (antoinefalisse/predictcpgait,
  MIT), PredictiveSimulations/ExperimentalData/ExperimentalData_{r,l}.mat: 4 strides from right
  heel strike and 3 from left heel strike, each time-normalised to 100 samples, with the lab's
  inverse dynamics and the vertical / fore-aft GRF (no centre of pressure). The left strides are
  mirrored (left written as right), since a stride here runs from right heel strike.
- leuven_adult_r1: a healthy adult (antoinefalisse/3dpredictsim, MIT), OpenSimModel/subject1
  IK_gait_1.mat, GRF_gait_1.mat, ID_gait_1.mat: the stride from the heel strike of the foot
  whose whole stance is on a plate.

Only the leg whose stance is wholly on a plate keeps the lab's moments (the other leg's moments
are written as nan: the lab's inverse dynamics had no force under one of its stances).
Needs numpy and scipy (Debian: python3-scipy).
Usage: /usr/bin/python3 tools/derive_corpus.py PREDICTCPGAIT_GIT_DIR 3DPREDICTSIM_GIT_DIR [OUT_DIR]
"""
import io
import os
import subprocess
import sys

import numpy as np
import scipy.io

G = 9.81  # the repositories' own (body_weight = body_mass * 9.81)
THRESHOLD_N = 20.0
D = 180.0 / np.pi
CP_MASS_KG = 33.1  # sum of subject1_MRI.osim's body masses
CP_THIGH_M, CP_SHANK_M = 0.395, 0.386  # subject1_MRI.osim: knee translation at 0-20 deg, talus
CP_HIP_OFFSET_M = {"r": (-0.0443968, -0.0673054, 0.0671603), "l": (-0.0384699, -0.0708953, -0.0646186)}
COLUMNS = ["hip_r_deg", "knee_r_deg", "ankle_r_deg", "hip_l_deg", "knee_l_deg", "ankle_l_deg",
           "pelvis_tilt_deg", "est_hip_r_x_m", "est_hip_r_y_m", "est_hip_l_x_m", "est_hip_l_y_m",
           "grf_r_fx_n", "grf_r_fy_n", "grf_r_cop_x_m", "grf_l_fx_n", "grf_l_fy_n",
           "grf_l_cop_x_m", "ankle_r_moment_nm", "knee_r_moment_nm", "hip_r_moment_nm",
           "ankle_l_moment_nm", "knee_l_moment_nm", "hip_l_moment_nm"]


def blob(git_dir, path):
    return subprocess.run(["git", "--git-dir", git_dir, "show", "HEAD:" + path], check=True,
                          capture_output=True).stdout


def commit(git_dir):
    return subprocess.run(["git", "--git-dir", git_dir, "rev-parse", "HEAD"], check=True,
                          capture_output=True, text=True).stdout.strip()


def rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def crossings(t, fy):
    """Times fy rises through / falls through THRESHOLD_N, linearly interpolated."""
    up, down = [], []
    for k in range(len(fy) - 1):
        a, b = fy[k] - THRESHOLD_N, fy[k + 1] - THRESHOLD_N
        if (a < 0) != (b < 0):
            tc = t[k] + (t[k + 1] - t[k]) * a / (a - b)
            (up if b >= 0 else down).append(tc)
    return up, down


def write(path, meta, cols):
    n = len(cols["time_s"])
    lines = ["# " + line for line in meta["comment"]]
    lines += [f"# {k}: {v}" for k, v in meta.items() if k != "comment"]
    lines.append("time_s," + ",".join(COLUMNS))
    for i in range(n):
        vals = [f"{cols['time_s'][i]:.6f}"] + [
            "nan" if not np.isfinite(cols[c][i]) else f"{cols[c][i]:.5f}" for c in COLUMNS]
        lines.append(",".join(vals))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def residual_bw(force_n, mass, idx):
    """RMS and max |pelvis residual force| in BW over samples idx."""
    v = np.abs(force_n[idx]) / (mass * G)
    return f"{np.sqrt(np.mean(v ** 2)):.3f}", f"{v.max():.3f}"


def stride_meta(comment, lab, condition, mass_kg, thigh_m, shank_m, speed_m_s, stride_s, ev,
                event_from, residual_bw):
    """One stride file's header: its source in words, subject, events (in s from the lead heel
    strike, written as right) and where the other leg's events came from, and the pelvis residual
    (RMS, largest) over single support in body weights."""
    return {
        "comment": comment,
        "lab": lab, "condition": condition,
        "subject_mass_kg": mass_kg,
        "subject_height_m": round((thigh_m + shank_m) / 0.491, 3),
        "thigh_length_m": thigh_m, "shank_length_m": shank_m,
        "speed_m_s": round(speed_m_s, 3), "stride_time_s": f"{stride_s:.6f}",
        "heel_strike_r_s": "0.000000", "toe_off_l_s": f"{ev['toe_off_other']:.6f}",
        "heel_strike_l_s": f"{ev['heel_strike_other']:.6f}", "toe_off_r_s": f"{ev['toe_off_lead']:.6f}",
        "toe_off_l_from": event_from["toe_off_other"],
        "heel_strike_l_from": event_from["heel_strike_other"],
        "pelvis_residual_single_support_rms_bw": residual_bw[0],
        "pelvis_residual_single_support_max_bw": residual_bw[1],
    }


def cp_strides(git_dir, lead):
    m = scipy.io.loadmat(io.BytesIO(blob(git_dir, "PredictiveSimulations/ExperimentalData/"
                                                 f"ExperimentalData_{lead}.mat")),
                         squeeze_me=True, struct_as_record=False)["ExperimentalData"]
    q_all = m.Q.subject1.Qs.all
    qd_all = m.Q.subject1.Qdots.all
    names = [str(c) for c in m.Q.subject1.Qs.colheaders]
    assert names == [str(c) for c in m.Torques.subject1.colheaders]
    assert [str(c) for c in m.GRFs.subject1.colheaders] == [
        "Fore-aft-r", "Vertical-r", "Lateral-r", "Fore-aft-l", "Vertical-l", "Lateral-l"]
    ix = {n: i for i, n in enumerate(names)}
    out = []
    for k in range(q_all.shape[2]):
        q, qd = q_all[:, :, k], qd_all[:, :, k]
        tau, grf = m.Torques.subject1.all[:, :, k], m.GRFs.subject1.all[:, :, k]
        # the samples' spacing from the source's own velocities: dq/dsample over dq/dt
        tx = q[:, ix["lower_torso_TX"]]
        dt = float(np.median(np.gradient(tx)[5:-5] / qd[5:-5, ix["lower_torso_TX"]]))
        t = np.arange(len(tx)) * dt
        out.append(dict(q=q, tau=tau, grf=grf, t=t, ix=ix, k=k + 1,
                        speed=float((tx[-1] - tx[0]) / t[-1])))
    return out


def cp_write(strides, lead, out_dir, source_commit, percents):
    other = "l" if lead == "r" else "r"
    gcol = {"r": (0, 1), "l": (3, 4)}
    for s in strides:
        q, tau, grf, t, ix = s["q"], s["tau"], s["grf"], s["t"], s["ix"]
        stride_s = float(t[-1])
        fy = {side: grf[:, gcol[side][1]] / 100 * CP_MASS_KG * G for side in "rl"}
        fx = {side: grf[:, gcol[side][0]] / 100 * CP_MASS_KG * G for side in "rl"}
        ev, source = {}, {}
        _, down = crossings(t, fy[lead])
        ev["toe_off_lead"] = down[0]
        up, down = crossings(t, fy[other])
        early = [x for x in down if x < 0.3 * stride_s]
        mid = [x for x in up if 0.3 * stride_s < x < 0.8 * stride_s]
        for key, found in (("toe_off_other", early), ("heel_strike_other", mid)):
            if found:
                ev[key], source[key] = found[0], "plate"
            else:
                ev[key], source[key] = percents[key] * stride_s, "mean of the other strides"
        # the source's angles are in degrees (its translations in m)
        rp = [rx(a / D) @ ry(b / D) @ rz(c / D) for a, b, c in
              zip(q[:, ix["lower_torso_RX"]], q[:, ix["lower_torso_RY"]], q[:, ix["lower_torso_RZ"]])]
        trans = q[:, [ix["lower_torso_TX"], ix["lower_torso_TY"], ix["lower_torso_TZ"]]]
        hip = {side: np.array([trans[i] + rp[i] @ np.array(CP_HIP_OFFSET_M[side])
                               for i in range(len(t))]) for side in "rl"}
        cols = {"time_s": t}
        # written as right = the stride's lead leg (mirrored for the left strides)
        for out_side, src in (("r", lead), ("l", other)):
            cols[f"hip_{out_side}_deg"] = q[:, ix[f"hip_flex_{src}"]]
            cols[f"knee_{out_side}_deg"] = q[:, ix[f"knee_flex_{src}"]]
            cols[f"ankle_{out_side}_deg"] = q[:, ix[f"ankle_flex_{src}"]]
            cols[f"est_hip_{out_side}_x_m"] = hip[src][:, 0]
            cols[f"est_hip_{out_side}_y_m"] = hip[src][:, 1]
            cols[f"grf_{out_side}_fx_n"] = fx[src]
            cols[f"grf_{out_side}_fy_n"] = fy[src]
            cols[f"grf_{out_side}_cop_x_m"] = np.full(len(t), np.nan)
            for j in ("ankle", "knee", "hip"):
                v = -tau[:, ix[f"{j}_flex_{src}"]] if src == lead else np.full(len(t), np.nan)
                cols[f"{j}_{out_side}_moment_nm"] = v
        cols["pelvis_tilt_deg"] = q[:, ix["lower_torso_RZ"]]
        ss = (t > ev["toe_off_other"]) & (t < ev["heel_strike_other"])
        res_rms, res_max = residual_bw(np.hypot(tau[:, ix["lower_torso_TX"]],
                                                tau[:, ix["lower_torso_TY"]]), CP_MASS_KG, ss)
        name = f"leuven_cp_{lead}{s['k']}"
        comment = [
            f"Stride {s['k']} from {'right' if lead == 'r' else 'left'} heel strike of a child with",
            "cerebral palsy (antoinefalisse/predictcpgait, Falisse et al. 2020, MIT licence, Copyright (c)",
            f"2020 Antoine Falisse; commit {source_commit}), ExperimentalData_{lead}.mat, by",
            "tools/derive_corpus.py." + (" Mirrored: the left leg written as right." if lead == "l" else ""),
            "Angles: hip flexion +, knee flexion +, ankle dorsiflexion + (deg), pelvis_tilt + posterior.",
            "Moments: the lab's inverse dynamics, extensor / plantarflexor + (N m), the lead leg only.",
            "GRF: ground on foot (N, from % body weight); no centre of pressure in the source."]
        meta = stride_meta(comment, "leuven_clinical", "cerebral_palsy", CP_MASS_KG, CP_THIGH_M,
                           CP_SHANK_M, s["speed"], stride_s, ev, source, (res_rms, res_max))
        write(os.path.join(out_dir, name + ".csv"), meta, cols)
        print(name, f"stride {stride_s:.3f} s, speed {s['speed']:.2f} m/s, events",
              {k: round(v / stride_s, 3) for k, v in ev.items()}, source,
              "pelvis residual SS rms/max BW", res_rms, res_max)


def cp_mean_percents(all_strides):
    """Per event of the non-lead leg, the mean fraction of the stride over the strides whose plate
    measured it."""
    found = {"toe_off_other": [], "heel_strike_other": []}
    for lead, strides in all_strides.items():
        other = "l" if lead == "r" else "r"
        col = 4 if other == "l" else 1
        for s in strides:
            fy = s["grf"][:, col] / 100 * CP_MASS_KG * G
            up, down = crossings(s["t"], fy)
            T = s["t"][-1]
            found["toe_off_other"] += [x / T for x in down if x < 0.3 * T]
            found["heel_strike_other"] += [x / T for x in up if 0.3 * T < x < 0.8 * T]
    return {k: float(np.mean(v)) for k, v in found.items()}


ADULT_MASS_KG = 62.0  # sum of subject1.osim's body masses
ADULT_THIGH_M, ADULT_SHANK_M = 0.397, 0.416  # subject1.osim: tibia and talus in their parents
ADULT_HIP_OFFSET_M = {"r": (-0.0682778, -0.0638354, 0.0823307), "l": (-0.0682778, -0.0638354, -0.0823307)}


def mat_table(git_dir, path, key):
    m = scipy.io.loadmat(io.BytesIO(blob(git_dir, path)), squeeze_me=True,
                         struct_as_record=False)[key]
    return {str(h): m.data[:, i] for i, h in enumerate(m.colheaders)}


def adult(git_dir, out_dir):
    base = "OpenSimModel/subject1/"
    ik = mat_table(git_dir, base + "IK/IK_gait_1.mat", "Qsall")
    idm = mat_table(git_dir, base + "ID/ID_gait_1.mat", "IDall")
    grf = mat_table(git_dir, base + "GRF/GRF_gait_1.mat", "GRFall")
    assert np.allclose(ik["time"], idm["time"])
    # plate 0 ("ground_force") is under the left foot (its hip is the flexed one at that contact,
    # its CoP at z < 0), plate 1 under the right
    plate = {"l": "", "r": "1_"}
    on, off = {}, {}
    for side, p in plate.items():
        up, down = crossings(grf["time"], grf[p + "ground_force_vy"])
        on[side], off[side] = up, down
    assert len(on["l"]) == 1 and len(off["l"]) == 1 and len(on["r"]) == 1 and len(off["r"]) == 1
    hs = on["l"][0]
    # Neither foot's next contact is on a plate. The double supports taken as equal: the left's
    # next heel strike is the first double support before the right's toe-off; the right's
    # toe-off inside the stride is its measured one less one stride.
    ds1 = off["l"][0] - on["r"][0]
    stride = off["r"][0] - ds1 - hs
    ev = {"toe_off_other": off["r"][0] - stride - hs, "heel_strike_other": on["r"][0] - hs,
          "toe_off_lead": off["l"][0] - hs}
    t_abs = np.linspace(hs, hs + stride, 101)
    assert t_abs[-1] <= ik["time"][-1]
    at = lambda series, x: np.interp(t_abs, x, series)
    q = {k: at(v, ik["time"]) for k, v in ik.items()}
    tau = {k: at(v, idm["time"]) for k, v in idm.items()}
    f = {k: at(v, grf["time"]) for k, v in grf.items()}
    r_pelvis = [rz(a / D) @ rx(b / D) @ ry(c / D) for a, b, c in
                zip(q["pelvis_tilt"], q["pelvis_list"], q["pelvis_rotation"])]
    trans = np.stack([q["pelvis_tx"], q["pelvis_ty"], q["pelvis_tz"]], axis=1)
    hip = {s: np.array([trans[i] + r_pelvis[i] @ np.array(ADULT_HIP_OFFSET_M[s])
                        for i in range(len(t_abs))]) for s in "rl"}
    cols = {"time_s": t_abs - hs, "pelvis_tilt_deg": q["pelvis_tilt"]}
    for out_side, src in (("r", "l"), ("l", "r")):  # mirrored: the lead (left) leg as right
        p = plate[src]
        cols[f"hip_{out_side}_deg"] = q[f"hip_flexion_{src}"]
        cols[f"knee_{out_side}_deg"] = -q[f"knee_angle_{src}"]
        cols[f"ankle_{out_side}_deg"] = q[f"ankle_angle_{src}"]
        cols[f"est_hip_{out_side}_x_m"] = hip[src][:, 0]
        cols[f"est_hip_{out_side}_y_m"] = hip[src][:, 1]
        fy = f[p + "ground_force_vy"]
        loaded = fy >= THRESHOLD_N
        cols[f"grf_{out_side}_fx_n"] = np.where(loaded, f[p + "ground_force_vx"], 0.0)
        cols[f"grf_{out_side}_fy_n"] = np.where(loaded, fy, 0.0)
        cols[f"grf_{out_side}_cop_x_m"] = np.where(loaded, f[p + "ground_force_px"], np.nan)
        lead = src == "l"
        nan = np.full(len(t_abs), np.nan)
        cols[f"ankle_{out_side}_moment_nm"] = -tau[f"ankle_angle_{src}_moment"] if lead else nan
        cols[f"knee_{out_side}_moment_nm"] = tau[f"knee_angle_{src}_moment"] if lead else nan
        cols[f"hip_{out_side}_moment_nm"] = -tau[f"hip_flexion_{src}_moment"] if lead else nan
    ss = (cols["time_s"] > ev["toe_off_other"]) & (cols["time_s"] < ev["heel_strike_other"])
    res_rms, res_max = residual_bw(np.hypot(tau["pelvis_tx_force"], tau["pelvis_ty_force"]),
                                   ADULT_MASS_KG, ss)
    speed = (q["pelvis_tx"][-1] - q["pelvis_tx"][0]) / stride
    comment = [
        "One stride from left heel strike of a healthy adult (antoinefalisse/3dpredictsim, Falisse et al.",
        f"2019, MIT licence, Copyright (c) 2019 antoinefalisse; commit {commit(git_dir)}),",
        "OpenSimModel/subject1 IK_gait_1, GRF_gait_1, ID_gait_1 (.mat), by tools/derive_corpus.py.",
        "Mirrored: the left leg written as right. Resampled to 101 samples over the stride.",
        "Angles: hip flexion +, knee flexion +, ankle dorsiflexion + (deg), pelvis_tilt + posterior.",
        "Moments: the lab's OpenSim inverse dynamics, extensor / plantarflexor + (N m), lead leg only.",
        "GRF: ground on foot (N), CoP in the lab frame (m); the other leg's first stance is on no plate.",
        "Stride end and the other leg's first toe-off estimated (equal double supports)."]
    meta = stride_meta(comment, "leuven_movement_lab", "healthy", ADULT_MASS_KG, ADULT_THIGH_M,
                       ADULT_SHANK_M, float(speed), stride, ev,
                       {"toe_off_other": "estimated", "heel_strike_other": "plate"},
                       (res_rms, res_max))
    write(os.path.join(out_dir, "leuven_adult_l1.csv"), meta, cols)
    print("leuven_adult_l1", f"stride {stride:.3f} s speed {speed:.2f}", ev, res_rms, res_max)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cp_dir, adult_dir = sys.argv[1], sys.argv[2]
    out_dir = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "data", "corpus")
    strides = {lead: cp_strides(cp_dir, lead) for lead in "rl"}
    percents = cp_mean_percents(strides)
    for lead in "rl":
        cp_write(strides[lead], lead, out_dir, commit(cp_dir), percents)
    adult(adult_dir, out_dir)


if __name__ == "__main__":
    main()
