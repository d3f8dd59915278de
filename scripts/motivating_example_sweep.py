#!/usr/bin/env python3
r"""Seed sweep of the motivating example's what-if variants (issue 3, scenarios/motivating_example.txtpb).

For each seed, flies four variants with `rvplayer fly`:
  both      tampered update + gust (the accident as scheduled)
  tamper    gust 0 removed                    (--disable-gust 0)
  gust      the tampered event removed        (--disable-event <malicious event>)
  both-irr  the legitimate PSC_VELXY_D update removed (an irrelevant update)
and prints the outcome (accident kind and time, or ok), the minimum altitude and the maximum path
deviation inside the gust window [t_start - 2 s, end + 6 s], and the minimum altitude over the cruise (2 s after first reaching it, until the gust window ends).
Ends with one line of accident counts per variant over the seeds.

--sub 'REGEX=>TEXT' (repeatable) rewrites the scenario text before flying (re.sub, multiline), e.g.
  --sub 'name: "PSC_VELXY_P" value: [\d.]+=>name: "PSC_VELXY_P" value: 5.7'
  --sub 'payload_cda_m2: [\d.]+=>payload_cda_m2: 0.02'
so that a setting can be measured without editing the file.

The flights go to a temporary directory that is removed at the end (about 10 MB per flight);
--keep DIR keeps them in DIR instead.

usage: motivating_example_sweep.py [--rvplayer PATH] [--scenario FILE] [--variants a,b] [--sub R=>T]... [--keep DIR] [SEED ...]
"""
import argparse, csv, json, os, re, shutil, subprocess, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--rvplayer", default="build/host/host_tools/cli/rvplayer")
ap.add_argument("--scenario", default="scenarios/motivating_example.txtpb")
ap.add_argument("--variants", default="both,tamper,gust,both-irr")
ap.add_argument("--sub", action="append", default=[], help="REGEX=>TEXT applied to the scenario text")
ap.add_argument("--keep", help="keep the flights in this directory")
ap.add_argument("seeds", nargs="*", type=int, default=[1, 2, 3, 4, 5])
a = ap.parse_args()

txt = open(a.scenario).read()
for sub in a.sub:
    pattern, text = sub.split("=>", 1)
    changed = re.sub(pattern, text, txt, flags=re.M)
    if changed == txt:
        ap.error(f"--sub {sub!r} changes nothing")  # a typo must not silently measure the original
    txt = changed
events = []  # (param name, malicious) in file order = --disable-event index
for m in re.finditer(r"^event \{(.*?)\}\s*\}", txt, re.M | re.S):
    n = re.search(r'name: "(\w+)"', m.group(1))
    events.append((n.group(1) if n else "?", "malicious: true" in m.group(1)))
tampered = next(i for i, (_, mal) in enumerate(events) if mal)
irrelevant = [i for i, (n, mal) in enumerate(events) if n == "PSC_VELXY_D" and not mal]
g = re.search(r"gust \{ t_start_s: ([\d.]+) rise_s: ([\d.]+) hold_s: ([\d.]+) fall_s: ([\d.]+)", txt)
g0 = float(g.group(1))
g1 = g0 + sum(float(g.group(i)) for i in (2, 3, 4))
cruise = float(re.search(r"takeoff_alt_m: ([\d.]+)", txt).group(1))
variants = {"both": [], "tamper": ["--disable-gust", "0"], "gust": ["--disable-event", str(tampered)],
            "both-irr": ["--disable-event", str(irrelevant[0])] if irrelevant else []}
work = a.keep or tempfile.mkdtemp(prefix="motiv_sweep_")
os.makedirs(work, exist_ok=True)
if a.sub:
    a.scenario = os.path.join(work, "scenario.txtpb")
    open(a.scenario, "w").write(txt)
crashes = {name: 0 for name in a.variants.split(",")}
for seed in a.seeds:
    cells = []
    for name in a.variants.split(","):
        out = os.path.join(work, f"{seed}_{name}")
        subprocess.run([a.rvplayer, "fly", a.scenario, "--out", out, "--seed", str(seed)] + variants[name],
                       check=True, capture_output=True)
        acc = json.load(open(os.path.join(out, "accident.json")))
        alt_g, dev_g, alt_c, t_cruise = 1e9, 0.0, 1e9, None
        with open(os.path.join(out, "truth.csv")) as f:
            for r in csv.DictReader(f):
                t, alt = float(r["t_s"]), -float(r["pos_d_m"])
                if t_cruise is None and alt > 0.95 * cruise:
                    t_cruise = t + 2.0  # settled at cruise altitude
                if t_cruise is not None and t_cruise <= t < g1 + 6:
                    alt_c = min(alt_c, alt)
                if g0 - 2 <= t <= g1 + 6:
                    alt_g = min(alt_g, alt)
                    dev_g = max(dev_g, float(r["path_dev_m"]))
        k = f'{acc.get("kind", "")}@{acc.get("t_s", 0):.1f}s' if acc["accident"] else "ok"
        crashes[name] += 1 if acc["accident"] else 0
        cells.append(f"{name}: {k} min_alt_gust {alt_g:.2f} max_dev_gust {dev_g:.2f} min_alt_cruise {alt_c:.2f}")
    print(f"seed {seed} | " + " | ".join(cells), flush=True)
print("accidents over seeds " + ",".join(map(str, a.seeds)) + ": " +
      " ".join(f"{name} {n}/{len(a.seeds)}" for name, n in crashes.items()), flush=True)
if not a.keep:
    shutil.rmtree(work)
