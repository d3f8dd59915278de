#!/usr/bin/env python3
r"""Random search for a motivating-example setting where only tampering + gust crashes (issue 3).

Complements motivating_example_sweep.py (one setting, by hand) with a search over many.
Written for the scenario's form before 2026-12-18 (its first event then: WPNAV_ACCEL at t 6;
scenarios/MOTIVATING_EXAMPLE.md has what it found). Its text patterns match only that form, so on
the form since 4469480 it stops at its first pattern check; give it the old one:
  git show 4469480~1:scenarios/motivating_example.txtpb > /tmp/old.txtpb; ... --scenario /tmp/old.txtpb

Each setting: a soft delivery tune set by t 0 events (PSC_VELXY_P P, ATC_INPUT_TC, ATC_ACCEL_R/P_MAX,
ANGLE_MAX), the tampered event raising PSC_VELXY_P to 9.5 x P, and payload / gust / turbulence
values, written into scenarios/motivating_example.txtpb's text (the file is not changed).
Screen (seeds 1-5): both >= 4/5, tampering alone (--disable-gust 0) 0/5, gust alone (tampered event
disabled) 0/5. Confirm (seeds 1-20): the same counts, then on every crashing seed the flight with each
legitimate event of the file disabled, one at a time (the t 0 tune events are the configuration,
not updates; a crash that a legitimate update also avoids is timing, not the tampering), and the calm-air latency of the tampered variant: median over 1 s
windows (t 15-37 s) of the largest roll/pitch excursion from the window mean, and the max path_dev
before the gust.  One flight at a time; flight dirs are deleted after reading.

Every setting is one JSON line in RESULTS (its values, turn time, gust start, screen counts and, if
it passed, the seeds 1-20 counts, the legitimate events whose removal avoided each crash and the
calm-air latency per seed).
The gust starts at the turn time of a calm untampered seed-1 flight (the switch to mission item 2)
plus the setting's onset offset.

usage: motivating_example_search.py [--rvplayer PATH] --out RESULTS.jsonl [--until HH:MM] [--seed N]
           [--max-settings N] [--p-range LO,HI] [--onset-range LO,HI] [--hold-range LO,HI]
       motivating_example_search.py --summary RESULTS.jsonl         (one line per confirmed setting)
       motivating_example_search.py --write N RESULTS.jsonl OUT.txtpb   (setting N as a scenario file)
"""
import argparse, collections, csv, datetime, json, math, os, random, re, shutil, statistics, subprocess, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--rvplayer", default="build/host/host_tools/cli/rvplayer")
ap.add_argument("--scenario", default="scenarios/motivating_example.txtpb")
ap.add_argument("--out", help="results, one JSON line per setting (appended)")
ap.add_argument("--max-settings", type=int, default=0, help="stop after this many settings (0 = until --until)")
ap.add_argument("--summary", metavar="RESULTS", help="summarise the confirmed settings of RESULTS and exit")
ap.add_argument("--write", nargs=3, metavar=("N", "RESULTS", "OUT"), help="write setting N as a scenario and exit")
ap.add_argument("--until", default="07:40", help="UTC HH:MM to stop starting new settings")
ap.add_argument("--seed", type=int, default=1, help="random seed of the search")
ap.add_argument("--p-range", default="0.5,2.0", help="tune PSC_VELXY_P range (tampered = 9.5 x)")
ap.add_argument("--onset-range", default="-5,1", help="gust onset relative to the turn, s")
ap.add_argument("--hold-range", default="3,8", help="gust hold, s")
a = ap.parse_args()
BASE = open(a.scenario).read()
TUNES = ["PSC_VELXY_P", "ATC_INPUT_TC", "ATC_ACCEL_R_MAX", "ATC_ACCEL_P_MAX", "ANGLE_MAX"]


def rng_range(text):
    lo, hi = map(float, text.split(","))
    return lo, hi


def sample(rng):
    return {"P": round(rng.uniform(*rng_range(a.p_range)), 3), "ATC_INPUT_TC": round(rng.uniform(0.1, 0.5), 3),
            "ACCEL_MAX": round(rng.uniform(30000, 110000)), "ANGLE_MAX": round(rng.uniform(2500, 4500)),
            "payload_kg": round(rng.uniform(0.3, 1.2), 3), "cda": round(rng.uniform(0.0, 0.06), 4),
            "gust_mps": round(rng.uniform(10.8, 13.8), 2), "rise_s": round(rng.uniform(0.5, 3.0), 2),
            "hold_s": round(rng.uniform(*rng_range(a.hold_range)), 2),
            "onset_vs_turn_s": round(rng.uniform(*rng_range(a.onset_range)), 2),
            "turb_mps": round(rng.uniform(0.5, 3.0), 2)}


def sub(txt, pattern, text):
    assert re.search(pattern, txt, re.M), pattern  # a stale pattern must not silently fly the original
    return re.sub(pattern, text, txt, count=1, flags=re.M)


def scenario(s, gust_t):
    tune_vals = [s["P"], s["ATC_INPUT_TC"], s["ACCEL_MAX"], s["ACCEL_MAX"], s["ANGLE_MAX"]]
    tune = "".join(f'event {{ t_s: 0 note: "tune" param_set {{ name: "{n}" value: {v} }} }}\n'
                   for n, v in zip(TUNES, tune_vals))
    t = sub(BASE, r"^event \{ t_s: 6 ", tune + "event { t_s: 6 ")
    t = sub(t, r'(malicious: true.*\n.*name: "PSC_VELXY_P" value: )[\d.]+', rf"\g<1>{9.5 * s['P']:.4f}")
    t = sub(t, r"^payload_kg: [\d.]+", f"payload_kg: {s['payload_kg']}")
    t = sub(t, r"^payload_cda_m2: [\d.]+", f"payload_cda_m2: {s['cda']}")
    t = sub(t, r"turbulence \{ intensity_mps: [\d.]+ \}", f"turbulence {{ intensity_mps: {s['turb_mps']} }}")
    t = sub(t, r"gust \{ t_start_s: [^}]*\}", f"gust {{ t_start_s: {gust_t:.2f} rise_s: {s['rise_s']} "
            f"hold_s: {s['hold_s']} fall_s: 2 speed_mps: {s['gust_mps']} dir_deg: 0 }}")
    return t


def event_indices(txt):
    ev = [m.group(1) for m in re.finditer(r"^event \{(.*?)\}\s*\}", txt, re.M | re.S)]
    mal = [i for i, e in enumerate(ev) if "malicious: true" in e]
    legit = [i for i, e in enumerate(ev) if "malicious: true" not in e and '"tune"' not in e]
    names = {i: re.search(r'name: "(\w+)"', ev[i]).group(1) for i in legit}
    return mal[0], legit, names


def fly(path, seed, extra, parse=None):
    out = os.path.join(WORK, "f")
    subprocess.run([a.rvplayer, "fly", path, "--out", out, "--seed", str(seed)] + extra,
                   check=True, capture_output=True)
    acc = json.load(open(os.path.join(out, "accident.json")))
    res = {"crash": bool(acc["accident"]), "kind": acc.get("kind"), "t": acc.get("flown_s")}
    if parse:
        res.update(parse(out))
    shutil.rmtree(out)
    return res


def turn_time(out):
    """when the autopilot switches to the corner's next leg (mission item 2)."""
    for r in csv.DictReader(open(os.path.join(out, "events.csv"))):
        if r["source"] == "autopilot" and r["kind"] == "mission_current" and float(r["value"]) == 2.0:
            return {"turn_t": float(r["t_s"])}
    return {"turn_t": None}


def latency(gust_t):
    def parse(out):
        wins, dev = {}, 0.0
        for r in csv.DictReader(open(os.path.join(out, "truth.csv"))):
            t = float(r["t_s"])
            if t < gust_t:
                dev = max(dev, float(r["path_dev_m"]))
            if 15.0 <= t < 37.0:
                wins.setdefault(int(t), []).append((float(r["roll_rad"]), float(r["pitch_rad"])))
        exc = []
        for w in wins.values():
            mr = sum(x[0] for x in w) / len(w)
            mp = sum(x[1] for x in w) / len(w)
            exc.append(math.degrees(max(max(abs(x[0] - mr), abs(x[1] - mp)) for x in w)))
        return {"wobble_deg": statistics.median(exc) if exc else None, "dev_pre_gust_m": dev}
    return parse


def counts(path, seeds, mal, gust_t, need_both=None):
    """both / tamper / gust crash seeds; stops early when the screen can no longer pass."""
    r = {"both": [], "tamper": [], "gust": [], "lat": []}
    for i, sd in enumerate(seeds):
        if fly(path, sd, [])["crash"]:
            r["both"].append(sd)
        if need_both is not None and len(r["both"]) + len(seeds) - i - 1 < need_both:
            return r, False
    for sd in seeds:
        f = fly(path, sd, ["--disable-gust", "0"], latency(gust_t))
        r["lat"].append((f["wobble_deg"], f["dev_pre_gust_m"]))
        if f["crash"]:
            r["tamper"].append(sd)
            if need_both is not None:
                return r, False
    for sd in seeds:
        if fly(path, sd, ["--disable-event", str(mal)])["crash"]:
            r["gust"].append(sd)
            if need_both is not None:
                return r, False
    return r, True


def legit_check(path, crash_seeds, legit):
    """per crashing seed: the legitimate events whose removal avoids the crash."""
    return {sd: [k for k in legit if not fly(path, sd, ["--disable-event", str(k)])["crash"]]
            for sd in crash_seeds}


def deadline():
    hh, mm = map(int, a.until.split(":"))
    now = datetime.datetime.now(datetime.timezone.utc)
    return now >= now.replace(hour=hh, minute=mm, second=0, microsecond=0)


def summary(results):
    for line in open(results):
        r = json.loads(line)
        if r["stage"] != "confirmed":
            continue
        c, names = r["confirm"], r["legit_names"]
        avoid = collections.Counter(names[str(k)] for v in r["legit"].values() for k in v)
        robust = sum(1 for v in r["legit"].values() if not v)
        print(f"n {r['n']} both {len(c['both'])}/20 tamper {len(c['tamper'])} gust {len(c['gust'])} "
              f"not-avoided-by-legit {robust}/{len(c['both'])} avoided-by {dict(avoid)} "
              f"wobble {statistics.median(x[0] for x in c['lat']):.1f} deg "
              f"dev-pre-gust {max(x[1] for x in c['lat']):.2f} m gust_t {r['gust_t']} {r['s']}")


def write(n, results, out):
    for line in open(results):
        r = json.loads(line)
        if r["n"] == int(n):
            open(out, "w").write(scenario(r["s"], r["gust_t"]))
            return
    ap.error(f"no setting {n} in {results}")


if a.summary:
    summary(a.summary)
    raise SystemExit(0)
if a.write:
    write(*a.write)
    raise SystemExit(0)
if not a.out:
    ap.error("--out is required for a search")
WORK = tempfile.mkdtemp(prefix="mex_search_")
rng = random.Random(a.seed)
path = os.path.join(WORK, "scenario.txtpb")
n = 0
while not deadline() and not (a.max_settings and n >= a.max_settings):
    s = sample(rng)
    n += 1
    open(path, "w").write(scenario(s, 40.0))
    mal, legit, names = event_indices(open(path).read())
    turn = fly(path, 1, ["--disable-gust", "0", "--disable-event", str(mal)], turn_time)["turn_t"]
    rec = {"n": n, "s": s, "turn_t": turn, "stage": "no_turn"}
    if turn is not None:
        gust_t = turn + s["onset_vs_turn_s"]
        open(path, "w").write(scenario(s, gust_t))
        rec.update(gust_t=round(gust_t, 2), stage="screened")
        r, ok = counts(path, [1, 2, 3, 4, 5], mal, gust_t, need_both=4)
        rec["screen"] = r
    if turn is not None and ok:
        r20, _ = counts(path, list(range(1, 21)), mal, gust_t)
        rec["confirm"] = r20
        rec["legit"] = legit_check(path, r20["both"], legit)
        rec["legit_names"] = names
        rec["stage"] = "confirmed"
        w = [x[0] for x in r20["lat"]]
        d = [x[1] for x in r20["lat"]]
        print(f"n {n} CONFIRM both {len(r20['both'])}/20 tamper {len(r20['tamper'])} gust {len(r20['gust'])} "
              f"legit-robust {sum(1 for v in rec['legit'].values() if not v)}/{len(rec['legit'])} "
              f"wobble {statistics.median(w):.1f} dev {max(d):.2f} {s}", flush=True)
    with open(a.out, "a") as f:
        f.write(json.dumps(rec) + "\n")
    if n % 20 == 0:
        print(f"{datetime.datetime.now(datetime.timezone.utc):%H:%M:%S} screened {n}", flush=True)
shutil.rmtree(WORK)
