#!/usr/bin/env python3
"""Real .trc marker files through `orthogait analyze`, one table row each (docs/files.md).

Each file is taken from a fetched mirror of its public repository (/work/.mirror/OWNER+NAME/repo,
`git show HEAD:PATH`), none is copied into this repository, and is analysed kinematics only
(`--fit none`, 1.70 m / 70 kg unless the row gives the subject), with the row's force-plate file
where it has one. The row says what the service recognised (the marker set, where each hip, knee
and ankle came from, the lab axes, the stride) or the refusal's message.

Usage: tools/trc_files_table.py [--binary build/bin/orthogait] [--write docs/files.md]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

MIRROR = "/work/.mirror"

# repository, path, licence, force-plate file (same repository) or None, height m, mass kg
FILES = [
    ("auberger/UPF_COMAK", "COMAK/data/STRATO_001/walking/W2_STRATO_ID_01.trc", "none stated",
     "COMAK/data/STRATO_001/walking/W2_STRATO_ID_01.mot", 1.70, 66.6),
    ("auberger/UPF_COMAK", "COMAK/data/STRATO_001/walking/W2_STRATO_ID_01.trc", "none stated",
     None, 1.70, 66.6),
    ("auberger/UPF_COMAK", "COMAK/data/STRATO_001/standing/Standing_STRATO_ID_01.trc",
     "none stated", None, 1.70, 66.6),
    ("Biomechanical-ToolKit/BTKData", "Input/TRCSamples/Gait.trc", "BSD-3-Clause", None, 1.70, 70),
    ("Biomechanical-ToolKit/BTKData", "Input/TRCSamples/SprintMotion.trc", "BSD-3-Clause", None,
     1.70, 70),
    ("opensim-org/opensim-core", "OpenSim/Common/Test/std_walking2_markers.trc", "Apache-2.0",
     None, 1.70, 70),
    ("opensim-org/opensim-core", "OpenSim/Common/Test/std_walking5_markers.trc", "Apache-2.0",
     None, 1.70, 70),
    ("opensim-org/opensim-core", "OpenSim/Sandbox/MatlabScripts/test_walking.trc", "Apache-2.0",
     None, 1.70, 70),
    ("opensim-org/opensim-core", "OpenSim/Examples/Moco/example3DWalking/markers_walk.trc",
     "Apache-2.0", None, 1.90, 85.27),
    ("opensim-org/opensim-core", "Bindings/Python/tutorials/resources/Tutorial 5/subject01_walk1.trc",
     "Apache-2.0", None, 1.80, 72.6),
    ("opensim-org/opensim-core",
     "Bindings/Java/Matlab/examples/testData/Subject01/MarkerData/walk_free_01.trc", "Apache-2.0",
     None, 1.80, 72.6),
    ("opensim-org/opensim-core", "OpenSim/Tests/shared/gait10dof18musc_walk_CRLF_line_ending.trc",
     "Apache-2.0", None, 1.80, 72.6),
    ("RealTimeBiomechanics/rtosim", "data/InverseKinematics/subject01_synthetic_marker_data.trc",
     "Apache-2.0", None, 1.80, 72.6),
    ("modenaxe/femoral-anteversion-paper",
     "4_run_simulations/Common_inputs/trc/PS_ngait_og_ss1.trc", "GPL-3.0", None, 1.70, 70),
]


def show(repo, path):
    git = os.path.join(MIRROR, repo.replace("/", "+"), "repo")
    commit = subprocess.run(["git", "-C", git, "rev-parse", "--short", "HEAD"], check=True,
                            capture_output=True, text=True).stdout.strip()
    data = subprocess.run(["git", "-C", git, "show", f"HEAD:{path}"], check=True,
                          capture_output=True).stdout
    return commit, data


def describe(result):
    if "error" in result:
        return "refused: " + result["error"]["message"][:300]
    parts = []
    m = result.get("marker_set")
    if m:
        by = {}
        for name, l in m["landmarks"].items():
            if name.split("_")[0] in ("hip", "knee", "ankle"):
                by.setdefault(l["source"], []).append(name)
        centres = "; ".join(f"{s}: {', '.join(sorted(n))}" for s, n in sorted(by.items()))
        parts.append(f"{m['recognised']} ({centres})")
    k = result.get("kinematics", {})
    if k.get("lab_axes"):
        parts.append(k["lab_axes"])
    e = result["events"]
    parts.append(f"stride from {e['stride_start_s']:.2f} s ({e['source']}, "
                 f"{e.get('complete_strides', 1)} complete)")
    if result.get("grf", {}).get("plates"):
        parts.append("plates " + ", ".join(f"{p['plate']} {p['foot']}"
                                          for p in result["grf"]["plates"]))
    codes = sorted({w["code"] for w in result.get("warnings", [])})
    if codes:
        parts.append("warnings " + ", ".join(codes))
    return "analysed: " + "; ".join(parts)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", default="build/bin/orthogait")
    ap.add_argument("--write")
    args = ap.parse_args()
    rows = ["| file (repository@commit) | licence | with | result |", "|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for repo, path, licence, grf, height, mass in FILES:
            try:
                commit, data = show(repo, path)
            except subprocess.CalledProcessError:
                rows.append(f"| `{path}` ({repo}) | {licence} | | not in the mirror |")
                continue
            trc = os.path.join(tmp, os.path.basename(path))
            with open(trc, "wb") as f:
                f.write(data)
            cmd = [args.binary, "analyze", "--kinematics", trc, "--height-m", str(height),
                   "--mass-kg", str(mass), "--fit", "none"]
            with_ = f"{height} m, {mass} kg"
            if grf:
                g = os.path.join(tmp, os.path.basename(grf))
                with open(g, "wb") as f:
                    f.write(show(repo, grf)[1])
                cmd += ["--grf", g]
                with_ += ", `" + os.path.basename(grf) + "`"
            run = subprocess.run(cmd, capture_output=True, text=True)
            try:  # a refusal's JSON comes on stderr
                text = describe(json.loads(run.stdout if run.returncode == 0 else run.stderr))
            except (json.JSONDecodeError, KeyError) as e:
                text = f"no JSON answer ({e})"
            rows.append(f"| `{path}` ({repo}@{commit}) | {licence} | {with_} | "
                        f"{text.replace('|', '/')} |")
    table = "\n".join(rows)
    if args.write:
        sys.path.insert(0, os.path.dirname(__file__))
        from replace_between_markers import replace_between_markers
        replace_between_markers(args.write, "trc_files", table)
    print(table)


if __name__ == "__main__":
    main()
