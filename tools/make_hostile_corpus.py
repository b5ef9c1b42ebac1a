#!/usr/bin/env python3
"""Writes tests/api/hostile/: 100 malformed or hostile analysis requests, each of which the server
must answer with a 4xx and a JSON error (never a 5xx, a hang or a crash). Standard library only;
deterministic, so the corpus regenerates byte for byte."""
import base64
import json
import math
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "api", "hostile")
# Requests the server must answer 200: warns-CODE.json with warning CODE, reads-*.json as read.
READABLE_OUT = os.path.join(os.path.dirname(OUT), "readable_c3d")
BASE = {"subject": {"height_m": 1.65, "mass_kg": 65.0}}
KIN = {"format": "segment_angles", "time_s": [i / 49 for i in range(50)],
       "angles_deg": {s: [1.0] * 50 for s in ["trunk", "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"]},
       "events": {"heel_strike_r_s": 0.0, "toe_off_l_s": 0.1, "heel_strike_l_s": 0.5, "toe_off_r_s": 0.6}}


def with_path(path, value, base=None):
    body = json.loads(json.dumps(base if base is not None else BASE))
    node = body
    for key in path[:-1]:
        node = node.setdefault(key, {})
    node[path[-1]] = value
    return json.dumps(body)


SAMPLES = os.path.join(os.path.dirname(OUT), "..", "..", "data", "samples")


def sample(name):
    with open(os.path.join(SAMPLES, name), encoding="utf-8") as f:
        return f.read()


def small_mot(labels, row, rows=25, header="Coordinates\ninDegrees=yes\n"):
    return header + "endheader\n" + "\t".join(labels) + "\n" + "".join(
        "%.3f\t%s\n" % (0.01 * i, row) for i in range(rows))


def file_cases(readable=None):
    """Hostile files: OpenSim kinematics conventions and force-plate (external loads) files."""
    kin_mot = {"format": "mot", "text": sample("winter_gait.mot")}
    plates = sample("winter_gait_grf.mot")
    labels = ["time", "pelvis_tilt", "hip_flexion_r", "knee_angle_r", "ankle_angle_r",
              "hip_flexion_l", "knee_angle_l", "ankle_angle_l"]
    grf_labels = ["time", "ground_force_vx", "ground_force_vy", "ground_force_px", "ground_force_py"]
    out = []

    def req(kinematics=None, grf=None):
        body = dict(BASE)
        if kinematics is not None:
            body["kinematics"] = kinematics
        if grf is not None:
            body["grf"] = grf
        body["options"] = {"fit": {"method": "none"}}
        return json.dumps(body)

    # Kinematics conventions.
    out.append(req(dict(kin_mot, convention="opensim")))
    out.append(req(dict(kin_mot, convention=2392)))
    out.append(req({"format": "csv", "text": sample("winter_gait.csv"), "convention": "gait2392"}))
    rajagopal_knees = small_mot(labels + ["knee_angle_r_beta"], "0\t10\t60\t0\t10\t60\t0\t60")
    out.append(req({"format": "mot", "text": rajagopal_knees, "convention": "gait2392"}))
    out.append(req({"format": "mot", "text": small_mot(labels, "0\t10\t60\t0\t10\t60\t0",
                                                       header="model=gait2392.osim\ninDegrees=yes\n")}))
    # Force-plate files.
    out.append(req(None, {"format": "mot", "text": plates}))
    out.append(req(kin_mot, {"format": "c3d", "text": plates}))
    out.append(req(kin_mot, {"format": "mot"}))
    out.append(req(kin_mot, {"format": "mot", "text": 42}))
    out.append(req(kin_mot, {"format": "mot", "text": plates, "right": {}}))
    out.append(req(kin_mot, {"format": "mot", "text": "time\tground_force_vx\n0\t1\n"}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(["time", "force"], "1")}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(grf_labels[:-1], "1\t2\t3")}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(grf_labels, "1\tx\t3\t4")}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(grf_labels, "1\t2\t3\t4", rows=5)}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(grf_labels, "1\t1e9\t3\t4")}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(grf_labels, "1\tnan\t3\t4")}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(grf_labels + ["ground_force_vx"], "1\t2\t3\t4\t5")}))
    out.append(req(kin_mot, {"format": "mot", "text": small_mot(grf_labels, "1\t2\t3\t4",
                                                                header="nRows=99\n")}))
    out.append(req(kin_mot, {"format": "mot", "text": plates.replace("0.01429500\t", "0.00000000\t", 1)}))
    out.append(req(kin_mot, {"format": "mot", "text": plates, "plate_to_foot": {"1_ground_force": "middle"}}))
    out.append(req(kin_mot, {"format": "mot", "text": plates, "plate_to_foot": ["right"]}))
    out.append(req(kin_mot, {"format": "mot", "text": plates, "plate_to_foot": {"2_ground_force": "right"}}))
    out.append(req(kin_mot, {"format": "mot", "text": plates,
                             "plate_to_foot": {"1_ground_force": "right", "2_ground_force": "left"}}))
    # On another clock (times shifted by 100 s), and the plates in millimetres.
    shifted = "\n".join(
        ("%.8f" % (float(l.split("\t")[0]) + 100) + l[l.index("\t"):]) if l[:1].isdigit() else l
        for l in plates.split("\n"))
    out.append(req(kin_mot, {"format": "mot", "text": shifted}))
    millimetres = "\n".join(
        "\t".join(c if i % 6 not in (4, 5) or i > 12 else "%.3f" % (float(c) * 1000)
                   for i, c in enumerate(l.split("\t"))) if l[:1].isdigit() else l
        for l in plates.split("\n"))
    out.append(req(kin_mot, {"format": "mot", "text": millimetres}))
    # Marker files.
    trc = sample("winter_gait.trc")
    trc_lines = trc.split("\n")
    out.append(req({"format": "trc", "text": "Frame#\tTime\n"}))
    out.append(req({"format": "trc", "text": trc.replace("\tmm\t", "\tinch\t", 1)}))
    out.append(req({"format": "trc", "text": trc.replace("RSHO", "XSHO", 1)}))
    out.append(req({"format": "trc", "text": "\n".join(trc_lines[:16])}))
    gap = list(trc_lines)
    gap[20] = "\t".join(c if i != 5 else "" for i, c in enumerate(gap[20].split("\t")))
    out.append(req({"format": "trc", "text": "\n".join(gap)}))
    bad = list(trc_lines)
    bad[30] = "\t".join(c if i != 8 else "1e99" for i, c in enumerate(bad[30].split("\t")))
    out.append(req({"format": "trc", "text": "\n".join(bad)}))
    back = list(trc_lines)
    back[10], back[11] = back[11], back[10]
    out.append(req({"format": "trc", "text": "\n".join(back)}))
    out.append(req({"format": "trc", "text": trc, "stride_time_s": 1.0}))
    # A name more than the file's marker columns hold: every later name one triple off (a name
    # that merely does not head its X column is read in order, as OpenSim reads it).
    out.append(req({"format": "trc", "text": trc.replace("\tRKNE\t", "\tRKNE\tXKNE", 1)}))
    out += c3d_cases(req, kin_mot, readable)
    return out


def c3d_cases(req, kin_mot, readable=None):
    """Hostile C3D trials (kinematics.data_base64, grf.format c3d): cut short, a wrong parameter
    block, absurd counts, NaN in a marker and in a force plate's channel, bad base64. With
    `readable` (a dict), it also receives the header/parameter disagreements that real writers
    make and the field's readers read (the parameters win): `warns-CODE` must carry warning CODE,
    `reads-...` is read as the sample is."""
    with open(os.path.join(SAMPLES, "winter_gait.c3d"), "rb") as f:
        good = f.read()
    data_start = (struct.unpack_from("<H", good, 16)[0] - 1) * 512
    frame_bytes = 11 * 16 + 12 * 4  # the sample's 11 markers (x, y, z, residual) and 12 channels

    def c3d(data, plates=True):
        kin = {"format": "c3d", "data_base64": base64.b64encode(data).decode("ascii")}
        return req(kin, {"format": "c3d"} if plates else None)

    def patched(offset, fmt, *value):
        b = bytearray(good)
        struct.pack_into(fmt, b, offset, *value)
        return bytes(b)

    def parameter_data(key):
        """The byte offset of parameter GROUP:NAME's values in the sample."""
        pos, groups, params = 512 + 4, {}, {}
        while True:
            n, gid = struct.unpack_from("<bb", good, pos)
            if n == 0:
                break
            name = good[pos + 2:pos + 2 + abs(n)].decode("ascii")
            offset = struct.unpack_from("<h", good, pos + 2 + abs(n))[0]
            if gid < 0:
                groups[-gid] = name
            else:
                ndims = good[pos + 5 + abs(n)]
                params[(gid, name)] = pos + 6 + abs(n) + ndims
            if offset == 0:
                break
            pos += 2 + abs(n) + offset
        group, name = key.split(":")
        return next(v for (g, n), v in params.items() if groups[g] == group and n == name)

    nan = math.nan
    if readable is not None:
        readable["warns-c3d_parameter_blocks"] = c3d(patched(512 + 2, "<B", 255))  # 255 declared
        # One frame's NaN marker is a one-frame gap: filled as the labs' software fills it.
        readable["warns-marker_gaps_filled"] = c3d(patched(data_start + frame_bytes * 30 + 16 * 4, "<f", nan))
        readable["warns-c3d_frame_count"] = c3d(patched(8, "<H", 65535))  # header: 65535 frames
        readable["warns-c3d_analog_layout"] = c3d(patched(4, "<H", 65535))  # 65535 analog values
        readable["warns-c3d_data_start"] = c3d(patched(parameter_data("POINT:DATA_START"), "<h", 2))
    return [
        c3d(good[: len(good) // 2]),                           # truncated in the data
        c3d(good[:300]),                                       # truncated in the header
        c3d(good[:1100]),                                      # truncated in the parameters
        c3d(patched(1, "<B", 0x51)),                           # not a C3D file
        c3d(patched(0, "<B", 5)),                              # the parameters in a data block
        c3d(patched(0, "<B", 1)),                              # the parameters in the header
        c3d(patched(0, "<B", 200)),                            # the parameters past the end
        c3d(patched(512 + 3, "<B", 90)),                       # an unknown processor
        c3d(patched(512 + 52, "<b", 7)),                       # POINT:USED of type 7
        c3d(patched(512 + 11, "<h", 30000)),                   # a record pointing past the section
        c3d(patched(512 + 11, "<h", -40)),                     # a record pointing backwards
        c3d(patched(2, "<H", 60000)),                          # 60000 points in the header
        c3d(patched(6, "<H", 200)),                            # first frame after the last
        c3d(patched(parameter_data("POINT:SCALE"), "<f", 0.0)),     # point scale 0
        c3d(patched(parameter_data("POINT:RATE"), "<f", nan)),      # frame rate NaN
        c3d(patched(parameter_data("POINT:UNITS"), "<2s", b"in")),  # inches
        c3d(patched(parameter_data("FORCE_PLATFORM:TYPE"), "<h", 3)),
        c3d(patched(parameter_data("FORCE_PLATFORM:CHANNEL"), "<h", 99)),
        c3d(patched(parameter_data("FORCE_PLATFORM:CORNERS"), "<12f", *[0.0] * 12)),
        c3d(patched(parameter_data("FORCE_PLATFORM:USED"), "<h", 30)),
        c3d(patched(parameter_data("ANALOG:SCALE"), "<f", nan)),
        c3d(patched(data_start + frame_bytes * 30 + 16 * 4 + 4, "<f", 1e30)),   # marker at 1e27 m
        c3d(patched(data_start + frame_bytes * 60 + 176 + 4 * 8, "<f", nan)),   # NaN in Fz2
        c3d(patched(data_start + frame_bytes * 60 + 176 + 4 * 8, "<f", 1e12)),  # 1e12 N in Fz2
        c3d(b"\x00" * 4096),
        c3d(os.urandom(0) + bytes(range(256)) * 8),
        req({"format": "c3d", "data_base64": "AAAA*AAA"}),
        req({"format": "c3d", "data_base64": ""}),
        req({"format": "c3d", "data_base64": 42}),
        req({"format": "c3d"}),
        req({"format": "c3d", "data_base64": "QQ", "text": "x"}),
        req(kin_mot, {"format": "c3d"}),
        req({"format": "c3d", "data_base64": base64.b64encode(good).decode("ascii")},
            {"format": "c3d", "data_base64": "QQ=="}),
        req({"format": "c3d", "data_base64": base64.b64encode(good).decode("ascii")},
            {"format": "c3d", "plate_to_foot": {"plate_9": "left"}}),
    ]


def main():
    os.makedirs(OUT, exist_ok=True)
    cases = []
    raw = ["", " ", "{", "}", "[", "null", "true", "42", "\"text\"", "{\"subject\":", "{\"subject\": {}}",
           "{\"subject\": {\"height_m\": 1.65, \"mass_kg\": 65.0}", "{'subject': 1}", "{\"subject\": NaN}",
           "{\"subject\": {\"height_m\": Infinity, \"mass_kg\": 65}}", "\x00\x01\x02", "[" * 5000 + "]" * 5000,
           "{\"a\":" * 2000 + "1" + "}" * 2000, "\ufeff{}", "{\"subject\": {\"height_m\": 1e400, \"mass_kg\": 65}}"]
    cases += raw
    bad_values = [-1, 0, 0.49, 2.51, "1.65", None, [], {}, True, 1e308, -1e308]
    for v in bad_values:
        cases.append(with_path(["subject", "height_m"], v))
    for v in [-65, 0, 9.99, 300.1, "65", None, [65], {"kg": 65}, False, 1e308]:
        cases.append(with_path(["subject", "mass_kg"], v))
    for field in ["heigth_m", "mass", "age", "name", "__proto__", "constructor"]:
        cases.append(with_path(["subject", field], 1))
    for field in ["kinematic", "option", "grf_", "patient", "extra"]:
        cases.append(with_path([field], {}))
    for path, v in [(["options", "model"], "paper7"), (["options", "model"], 6), (["options", "modle"], "foot7"),
                    (["options", "filter_cutoff_hz"], 0), (["options", "filter_cutoff_hz"], 1000),
                    (["options", "double_support"], "magic"), (["options", "samples"], 3),
                    (["options", "samples"], 10 ** 9), (["options", "samples"], 12.5),
                    (["options", "fit", "method"], "genetic"), (["options", "fit", "seed"], -1),
                    (["options", "fit", "seed"], 0.5), (["options", "fit", "max_evaluations"], 10 ** 12),
                    (["options", "fit", "population"], -3), (["options", "fit", "step_s"], 0),
                    (["options", "fit", "effort_weight"], -1), (["options", "fit", "ga_algorithm"], "de"),
                    (["options", "fit", "threads"], 64), (["options", "stiffness", "k_max_nm_per_radd"], 30),
                    (["options", "stiffness", "k_min_nm_per_rad"], -5), (["options", "stiffness", "k_max_nm_per_rad"], -1),
                    (["options", "stiffness", "points"], 1), (["options", "stiffness", "points"], 10 ** 7),
                    (["options", "stiffness", "side"], "middle"), (["options", "stiffness", "engagement"], "both"),
                    (["options", "stiffness", "rest_angle_deg"], "best"), (["options", "stiffness", "rest_angle_deg"], 90),
                    (["options", "stiffness", "refit"], "yes"), (["options", "stiffness", "refit_points"], 3),
                    (["options"], []), (["options", "fit"], "local"), (["grf"], []),
                    (["grf", "right"], {"percent_gait_cycle": [0, 1]}), (["grf", "middle"], {})]:
        cases.append(with_path(path, v))
    kin_cases = []
    k = json.loads(json.dumps(KIN)); k["time_s"] = k["time_s"][:10]; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["time_s"][20] = 0.1; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["angles_deg"]["knee_r"] = [1.0] * 50; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); del k["angles_deg"]["foot_l"]; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["angles_deg"]["trunk"][5] = 1000; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["angles_deg"]["trunk"] = [1.0] * 49; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["angles_deg"]["trunk"][3] = "x"; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["events"]["heel_strike_l_s"] = 0.05; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["events"]["toe_off_r_s"] = 5.0; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["events"]["heel_strike_r_s"] = 0.5; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["events"]["extra_s"] = 0.5; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["format"] = "xls"; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["stride_time_s"] = 1.0; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["time_s"] = [t * 100 for t in k["time_s"]]; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["hip_position_m"] = {"x": [0.0] * 3, "y": [0.0] * 50}; kin_cases.append(k)
    k = json.loads(json.dumps(KIN)); k["percent_gait_cycle"] = [0, 50, 100]; kin_cases.append(k)
    for k in kin_cases:
        cases.append(json.dumps(dict(BASE, kinematics=k)))
    cases.append(json.dumps(dict(BASE, kinematics="walking")))
    cases.append(json.dumps({"subject": {"height_m": 1.65, "mass_kg": 65.0, "segment_lengths_m": {"shank": 9}}}))
    cases.append(json.dumps({"subject": {"height_m": 1.65, "mass_kg": 65.0, "segment_lengths_m": {"arm": 0.3}}}))
    cases.append(json.dumps({"subject": "x" * 100000}))
    while len(cases) < 100:
        cases.append(with_path(["subject", "height_m"], "%d" % len(cases)))
    readable = {}
    cases = cases[:100] + file_cases(readable)
    # A CRS2 population below its simplex (2n + 1), found by the analysis fuzzer.
    cases.append(json.dumps({"subject": {"height_m": 1.65, "mass_kg": 65.0},
                             "options": {"fit": {"method": "ga", "ga_algorithm": "crs2_lm", "population": 3}}}))
    for name in os.listdir(OUT):
        os.remove(os.path.join(OUT, name))
    for i, c in enumerate(cases):
        with open(os.path.join(OUT, "%03d.json" % i), "w", encoding="utf-8", newline="") as f:
            f.write(c)
    os.makedirs(READABLE_OUT, exist_ok=True)
    for code, c in readable.items():
        with open(os.path.join(READABLE_OUT, code + ".json"), "w", encoding="utf-8", newline="") as f:
            f.write(c)
    print("wrote %d requests to %s and %d to %s" % (len(cases), OUT, len(readable), READABLE_OUT))


if __name__ == "__main__":
    main()
