#!/usr/bin/env python3
"""Held-out ladder of the identification, through the CLI: rigs unlike the mysteries'
base (m 0.16, B 0.35, another sweep), each hiding one effect at values the tests do not
use, at 2 amplitudes x 3 seeds, plus a rig hiding nothing. A case is ok when the first
verdict is the hidden effect and the next (with it in the model) is none.

    cargo build --release && python3 scripts/heldout_ladder.py [path/to/arclab]

Not part of the test suite: a judge of identification changes on data they were not
built on (2026-12-16: 51/51 after the presliding-travel bound, 50/51 before)."""
import json, subprocess, sys, os, tempfile
B = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "target", "release", "arclab")
tmp = tempfile.mkdtemp()
def run(args):
    p = subprocess.run([B] + args, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr
BASE = ["--set", "rig.mass_v_s2_per_m=0.16", "--set", "rig.viscous.b_v_s_per_m=0.35",
        "--set", "trajectory.amplitude_m=0.07", "--set", "trajectory.f_end_hz=2.6"]
CASES = {
  "cogging":   [("cogging", ["rig.cogging.pitch_m=0.03", "rig.cogging.harmonics=[{\"amplitude\":A,\"phase_rad\":0.7}]"], [0.03, 0.1])],
  "ripple":    [("ripple", ["rig.ripple.pitch_m=0.03", "rig.ripple.harmonics=[{\"amplitude\":A,\"phase_rad\":0.3}]"], [0.04, 0.1])],
  "offset":    [("offset", ["rig.offset.offset_v=A"], [0.03, -0.08])],
  "asymmetry": [("asymmetry", ["rig.viscous-asymmetry.delta_b_v_s_per_m=A"], [0.08, 0.15])],
  "spring":    [("spring", ["rig.spring.stiffness_v_per_m=A", "rig.spring.rest_m=0.15"], [1.5, 4.0])],
  "position-friction": [("position-friction", ["rig.position-friction.start_m=-0.02", "rig.position-friction.end_m=0.02", "rig.position-friction.extra_v=A"], [0.05, 0.12])],
  "payload":   [("payload", ["rig.payload.time_s=7.5", "rig.payload.mass_ratio=A"], [1.25, 1.6])],
  "stribeck":  [("stribeck", ["rig.stribeck.alpha1_v=A", "rig.stribeck.vs_mps=0.004"], [0.05, 0.12])],
  "none":      [(None, [], [0])],
}
rows = []
for name, variants in CASES.items():
    for expect, sets, amps in variants:
        for amp in amps:
            for seed in (11, 12, 13):
                data = os.path.join(tmp, f"{name}-{amp}-{seed}.csv")
                s = []
                for kv in sets:
                    s += ["--set", kv.replace("A", str(amp))]
                c, o, e = run(["mystery", "honest-rig", "--seed", str(seed)] + BASE + s + ["--out", data])
                if c != 0:
                    rows.append((name, amp, seed, "MYSTERY FAILED " + e.strip()[:120])); print(*rows[-1]); continue
                model = []
                ladder = []
                for step in range(4):
                    mf = os.path.join(tmp, "model.json")
                    json.dump({"effects": model}, open(mf, "w"))
                    c, o, e = run(["diagnose", data, "--model", mf, "--json"])
                    if c != 0:
                        ladder.append("ERR:" + e.strip()[:100]); break
                    d = json.loads(o)
                    v = d.get("verdict")
                    ladder.append(str(v))
                    if v is None or v in model: break
                    model.append(v)
                ok = ladder == ([str(expect), "None"] if expect else ["None"])
                rows.append((name, amp, seed, ("ok   " if ok else "FAIL ") + " -> ".join(ladder)))
                print(*rows[-1], flush=True)
fails = [r for r in rows if not r[3].startswith("ok")]
print(f"\n{len(rows) - len(fails)}/{len(rows)} ok")
