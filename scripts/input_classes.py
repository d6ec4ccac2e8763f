#!/usr/bin/env python3
"""Bad and unusual inputs to the `arclab` CLI, by class, and what each one gets.

Usage: python3 scripts/input_classes.py [--bin target/release/arclab] [--list]

Builds every input in a temporary folder from the CLI's own mystery records, runs it
with a time limit, and sorts the outcome of each case into:

- clear error: exit 2 with a message that names the expected cause;
- handled right: exit 0 with the expected verdict (or finding, for a record defect);
- unclear error: exit 2, but the message does not name the expected cause;
- silently wrong: exit 0 with another verdict, or without the expected finding;
- panic: exit 101 (or a signal);
- hang: no answer within the time limit.

Prints one table row per class and, with --list, every case. Exits 1 when any case
panics, hangs or is silently wrong. The expected outcome of each case is written
below beside it: what a user of the field would want, not what the program does.
"""

import argparse
import json
import os
import random
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIMIT_S = 120


def read_rows(path):
    lines = open(path).read().splitlines()
    head = [l for l in lines if l.startswith("#") or not (l[:1].isdigit() or l[:1] == "-")]
    rows = [l.split(",") for l in lines if l not in head]
    return head, rows


def write(path, head, rows, sep=",", eol="\n"):
    with open(path, "w", newline="") as f:
        f.write(eol.join(head + [sep.join(r) for r in rows]) + eol)
    return path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "release", "arclab"))
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="arclab-inputs-")
    p = lambda name: os.path.join(tmp, name)

    def run(args):
        try:
            r = subprocess.run([a.bin] + args, capture_output=True, text=True, timeout=LIMIT_S)
            return r.returncode, r.stdout, r.stderr
        except subprocess.TimeoutExpired:
            return None, "", ""

    for rig, seed in [("honest-rig", 5), ("bumpy-road", 5), ("sticky-slow", 5), ("uphill", 5)]:
        run(["mystery", rig, "--seed", str(seed), "--out", p(f"{rig}.csv")])
    honest, bumpy = p("honest-rig.csv"), p("bumpy-road.csv")
    head, rows = read_rows(honest)
    cols = head[-1].split(",")
    ti, ui, xi = cols.index("t"), cols.index("u"), cols.index("x")
    bhead, brows = read_rows(bumpy)
    rnd = random.Random(7)

    def variant(name, f, src=(head, rows)):
        h, r = [list(x) for x in (src[0],)][0], [list(x) for x in src[1]]
        h, r = f(list(h), r)
        return write(p(name), h, r)

    def set_col(r, i, g):
        for row in r:
            row[i] = repr(g(float(row[i])))
        return r

    def spikes(h, r):
        for _ in range(15):
            k = rnd.randrange(100, len(r) - 100)
            r[k][xi] = repr(float(r[k][xi]) + 2e-3 * rnd.choice([-1, 1]))
        return h, r

    def frozen(h, r):
        k = len(r) // 2
        for j in range(k, k + 500):
            r[j][xi] = r[k - 1][xi]
        return h, r

    def join(h, r):
        for c in (len(r) // 3, 2 * len(r) // 3):
            for j in range(c, len(r)):
                r[j][xi] = repr(float(r[j][xi]) + 5.9e-3)
        return h, r

    def rezero(h, r):
        for j in range(len(r) // 2, len(r)):
            r[j][xi] = repr(float(r[j][xi]) - 5e-3)
        return h, r

    def clip(h, r):
        s = sorted(abs(float(x[ui])) for x in r)
        lvl = s[int(0.7 * len(s))]
        return h, set_col(r, ui, lambda u: max(-lvl, min(lvl, u)))

    def dropped(h, r):
        dt = float(r[1][ti]) - float(r[0][ti])
        k = len(r) // 2
        r = r[:k] + r[k + 200 :]
        for j, row in enumerate(r):
            row[ti] = repr(j * dt)
        return h, r

    def header(new):
        return lambda h, r: (h[:-1] + [new], r)

    def decimate(every):
        return lambda h, r: (h, r[::every])

    ok_none = ("verdict", r"^verdict: none: explained down to the noise floor")
    cogging = ("verdict", r"^verdict: cogging")

    def finding(rx, verdict=r"^verdict: none: explained"):
        return ("finding", rx, verdict)

    def err(rx):
        return ("error", rx)

    model = lambda name, text: open(p(name), "w").write(text) and p(name)
    cases = []
    add = lambda cls, name, args, expect: cases.append((cls, name, args, expect))

    # CSV formats
    add("CSV format", "semicolon separated", ["diagnose", write(p("semi.csv"), head, rows, sep=";")], err(r"line|column|separat|comma"))
    add("CSV format", "tab separated", ["diagnose", write(p("tab.csv"), head, rows, sep="\t")], err(r"line|column|separat|comma"))
    add("CSV format", "CRLF line ends", ["diagnose", write(p("crlf.csv"), head, rows, eol="\r\n")], ok_none)
    add("CSV format", "no header", ["diagnose", write(p("nohead.csv"), [], rows)], err(r"header"))
    add("CSV format", "columns in another order (x,u,t)", ["diagnose", write(p("order.csv"), ["x,u,t"], [[r[xi], r[ui], r[ti]] for r in rows])], ok_none)
    add("CSV format", "extra column", ["diagnose", write(p("extra.csv"), ["t,u,x,temp_c"], [[r[ti], r[ui], r[xi], "21.5"] for r in rows])], ok_none)
    add("CSV format", "decimal commas (quoted)", ["diagnose", write(p("comma.csv"), ["t;u;x"], [[v.replace(".", ",") for v in (r[ti], r[ui], r[xi])] for r in rows], sep=";")], err(r"line|column|decimal|separat"))
    add("CSV format", "empty file", ["diagnose", write(p("empty.csv"), [], [])], err(r"empty|header|no data|line"))
    add("CSV format", "header only", ["diagnose", write(p("headonly.csv"), ["t,u,x"], [])], err(r"sample|row|data"))
    with open(p("bin.csv"), "wb") as f:
        f.write(bytes(rnd.randrange(256) for _ in range(4000)))
    add("CSV format", "binary file", ["diagnose", p("bin.csv")], err(r"not UTF-8"))
    add("CSV format", "UTF-8 byte order mark", ["diagnose", write(p("bom.csv"), ["\ufeff" + head[-1]], rows)], ok_none)
    bad = [list(r) for r in rows]
    bad[1000][ui] = "NaN"
    add("CSV format", "a NaN cell", ["diagnose", write(p("nan.csv"), head, bad)], err(r"line 100\d.*column \"?u"))
    bad = [list(r) for r in rows]
    bad[2000][xi] = "abc"
    add("CSV format", "a text cell", ["diagnose", write(p("text.csv"), head, bad)], err(r"line 200\d.*column \"?x"))
    add("CSV format", "ten rows", ["diagnose", write(p("ten.csv"), head, rows[:10])], err(r"samples|too short|fewer"))
    # Units
    add("units", "t [ms] over seconds", ["diagnose", variant("tms.csv", header("t [ms],u,x,yd"))], err(r"data\.t|sample"))
    add("units", "t in ms without a header unit", ["diagnose", variant("tms2.csv", lambda h, r: (h, set_col(r, ti, lambda t: t * 1e3)))], err(r"milliseconds"))
    add("units", "u [mV] over volts", ["diagnose", variant("umv.csv", header("t,u [mV],x,yd"))], err(r"too small for volts"))
    add("units", "u in mV without a header unit", ["diagnose", variant("umv2.csv", lambda h, r: (h, set_col(r, ui, lambda u: u * 1e3)))], err(r"millivolts"))
    add("units", "x in mm without a header unit", ["diagnose", variant("xmm.csv", lambda h, r: (h, set_col(r, xi, lambda x: x * 1e3)))], err(r"millimetres"))
    add("units", "x [mm] over metres", ["diagnose", variant("xmm2.csv", header("t,u,x [mm],yd"))], err(r"name the column `x \[m\]`"))
    add("units", "an unknown unit u [kV]", ["diagnose", variant("ukv.csv", header("t,u [kV],x,yd"))], err(r"kV.*(V|mV)|unit"))
    add("units", "x quantised to 1 mm", ["diagnose", variant("x1mm.csv", lambda h, r: (h, set_col(r, xi, lambda x: round(x * 1e3) * 1e-3)))], err(r"coarse"))
    # Time base
    add("time base", "200 samples dropped, t renumbered", ["diagnose", variant("drop.csv", dropped)], finding(r"join of two logs"))
    add("time base", "200 samples missing from t", ["diagnose", write(p("gap.csv"), head, rows[: len(rows) // 2] + rows[len(rows) // 2 + 200 :])], err(r"uniform"))
    add("time base", "t jittered by 5 %", ["diagnose", variant("jit.csv", lambda h, r: (h, [[repr(float(x[ti]) + 1e-5 * rnd.uniform(-1, 1))] + x[1:] for x in r]))], err(r"uniform"))
    # Every fifth sample of a 5 kHz closed-loop log, with no anti-alias filter: the
    # controller's noise above 500 Hz folds into the band. Not named as aliasing (yet),
    # but no physical effect may be named either.
    add("time base", "every 5th sample (1 kHz, aliased)", ["diagnose", variant("k1.csv", decimate(5))], ("verdict", r"^verdict: none"))
    add("time base", "decimated to 100 Hz", ["diagnose", variant("h100.csv", decimate(50))], err(r"cut-off|sample"))
    add("time base", "t running backwards", ["diagnose", variant("back.csv", lambda h, r: (h, set_col(r, ti, lambda t: -t)))], err(r"increas|uniform|step"))
    # Record defects
    add("record defect", "encoder frozen 100 ms", ["diagnose", variant("frozen.csv", frozen)], finding(r"frozen encoder"))
    add("record defect", "15 spikes of 2 mm", ["diagnose", variant("spikes.csv", spikes)], finding(r"spike"))
    add("record defect", "two joins of 5.9 mm", ["diagnose", variant("join.csv", join)], finding(r"re-zero|join"))
    add("record defect", "one 5 mm re-zero", ["diagnose", variant("rezero.csv", rezero)], finding(r"re-zero"))
    add("record defect", "u clipped at its 70 % level", ["diagnose", variant("clip.csv", clip)], err(r"clipped|spoiled"))
    add("record defect", "15 spikes on the cogging rig", ["diagnose", variant("bspikes.csv", spikes, (bhead, brows))], finding(r"spike", r"^verdict: cogging"))
    add("record defect", "encoder frozen on the cogging rig", ["diagnose", variant("bfrozen.csv", frozen, (bhead, brows))], finding(r"frozen encoder", r"^verdict: cogging"))
    # Signals that are not what the model reads
    add("signals", "u + 0.5 V (an inclined axis)", ["diagnose", variant("u05.csv", lambda h, r: (h, set_col(r, ui, lambda u: u + 0.5)))], ("verdict", r"^verdict: offset"))
    add("signals", "x with its sign flipped", ["diagnose", variant("flip.csv", lambda h, r: (h, set_col(r, xi, lambda x: -x)))], err(r"flipped"))
    add("signals", "u and x swapped", ["diagnose", write(p("swap.csv"), ["t,u,x"], [[r[ti], r[xi], r[ui]] for r in rows])], err(r"swapped"))
    add("signals", "u all zero", ["diagnose", variant("u0.csv", lambda h, r: (h, set_col(r, ui, lambda u: 0.0)))], err(r"u does not move"))
    add("signals", "x constant", ["diagnose", variant("x0.csv", lambda h, r: (h, set_col(r, xi, lambda x: 0.01)))], err(r"x does not move"))
    # Model files
    add("model file", "a valid model [cogging] on the cogging rig", ["diagnose", bumpy, "--model", model("m1.json", '["cogging"]')], ("verdict", r"^verdict: none"))
    add("model file", "a misspelt effect (coging)", ["diagnose", bumpy, "--model", model("m2.json", '["coging"]')], err(r"cogging"))
    add("model file", "not JSON", ["diagnose", bumpy, "--model", model("m3.json", "cogging, ripple")], err(r"JSON|line|column"))
    add("model file", "a misspelt key", ["diagnose", bumpy, "--model", model("m4.json", '{"efects": ["cogging"]}')], err(r"effects"))
    add("model file", "an empty model", ["diagnose", bumpy, "--model", model("m5.json", "[]")], cogging)
    add("model file", "offset and asymmetry on the cogging rig", ["diagnose", bumpy, "--model", model("m6.json", '["asymmetry", "offset"]')], cogging)
    add("model file", "a missing file", ["diagnose", bumpy, "--model", p("nope.json")], err(r"nope\.json"))
    # Flags
    for v, rx in [("0", r"cut-off|cutoff"), ("1e-16", r"cut-off must be above"), ("1e9", r"cut-off|Nyquist|sample"), ("-5", r"cut-off|cutoff|positive"), ("nan", r"cut-off|cutoff|number|finite")]:
        add("flags", f"--cutoff-hz {v}", ["diagnose", honest, f"--cutoff-hz={v}"], err(rx))
    add("flags", "--count-m -1", ["diagnose", honest, "--count-m=-1"], err(r"count"))
    add("flags", "--count-m 1e300", ["diagnose", honest, "--count-m=1e300"], err(r"count"))
    add("flags", "--window 2,1", ["simulate", "--window", "2,1"], err(r"window"))
    add("flags", "an unknown flag --cutof-hz", ["diagnose", honest, "--cutof-hz", "50"], err(r"cutoff-hz"))
    # Extreme --set values
    add("--set", "1 MHz and 1000 substeps", ["simulate", "--set", "sensor.sample_rate_hz=1000000", "--set", "substeps=1000"], err(r"plant steps"))
    add("--set", "a negative mass", ["simulate", "--set", "rig.mass_v_s2_per_m=-1"], err(r"mass"))
    add("--set", "a misspelt key rig.cogin", ["simulate", "--set", "rig.cogin=on"], err(r"cogging"))
    add("--set", "a 1 m encoder", ["simulate", "--set", "sensor.resolution_m=1"], err(r"encoder|resolution"))
    add("--set", "a 1 s current lag", ["simulate", "--set", "rig.current_lag_s=1"], err(r"lag"))
    add("--set", "k1 = 1e9", ["simulate", "--set", "controller.k1_per_s=1e9"], err(r"diverg|gain|k1|saturat"))
    add("--set", "a run of 1e9 s", ["simulate", "--set", "duration_s=1e9"], err(r"plant steps|samples|duration"))

    outcomes = {}
    listing = []
    for cls, name, args, expect in cases:
        code, out, errtext = run(args)
        if code is None:
            got = "hang"
        elif code not in (0, 2):
            got = "panic"
        elif expect[0] == "error":
            got = "clear error" if code == 2 and re.search(expect[1], errtext, re.I) else ("unclear error" if code == 2 else "silently wrong")
        elif expect[0] == "verdict":
            got = "handled right" if code == 0 and re.search(expect[1], out, re.M) else ("unclear error" if code == 2 else "silently wrong")
        else:  # finding
            right = code == 0 and re.search(expect[1], out, re.I) and re.search(expect[2], out, re.M)
            got = "handled right" if right else ("unclear error" if code == 2 else "silently wrong")
        outcomes.setdefault(cls, []).append(got)
        detail = (errtext.strip().splitlines() or [""])[0] if code == 2 else next((l for l in out.splitlines() if l.startswith("verdict")), "")
        listing.append(f"| {cls} | {name} | {got} | {detail[:140]} |")

    kinds = ["clear error", "handled right", "unclear error", "silently wrong", "panic", "hang"]
    print("| class | cases | " + " | ".join(kinds) + " |")
    print("|---|---|" + "---|" * len(kinds))
    total = {k: 0 for k in kinds}
    for cls, got in outcomes.items():
        print(f"| {cls} | {len(got)} | " + " | ".join(str(got.count(k)) for k in kinds) + " |")
        for k in kinds:
            total[k] += got.count(k)
    print(f"| all | {len(cases)} | " + " | ".join(str(total[k]) for k in kinds) + " |")
    if a.list:
        print("\n| class | case | outcome | what it said |\n|---|---|---|---|")
        print("\n".join(listing))
    bad = total["panic"] + total["hang"] + total["silently wrong"]
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
