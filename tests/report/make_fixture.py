#!/usr/bin/python3
"""Builds a teleop-report batch fixture from real single runs of teleop-console.

    make_fixture.py SRC OUT [--log-every N] [--trace-every N] [--max-time T] [--version V]

SRC holds trials/<scenario stem>/seed-<seed>/{log.csv,trace.csv,metrics.json}, one folder per
run (teleop-console --headless --scenario ... --seed S --out SRC/trials/<stem>/seed-S). OUT gets
the same trial folders, optionally cut at T seconds and decimated (every N-th row, numbers
rounded to 5 decimals) to keep a committed fixture small, plus results.csv and summary.json in
the batch layout of issue 5 (docs/report.md). hw_stroke_breaks is counted from the full trace
(a new stroke after a gap longer than 1.5 ms); other handwriting metrics are left out.
Standard library only.

tests/report/fixture/ was made this way (before the batch scenarios existed): A, B and C are
resources/scenarios/simbody-wall-demo.yaml with the device replaced by `plugin:
simulated_operator, text: ACG`; C with saturation threshold [4, 4, 4] (so the fixture has
saturation intervals), B with `controller.saturation.enabled=false`, A also with `feedback:
measured_cosh`; freehand is resources/scenarios/freehand.yaml. Seeds A 1, B 1, C 1-2, freehand 1:
    make_fixture.py SRC tests/report/fixture --log-every 100 --trace-every 10 --max-time 15
"""
import argparse
import csv
import json
import os
import statistics

METRICS = ["md_N", "delta_fmax_N", "mean_force_N", "peak_force_N", "max_force_norm_N",
           "max_rendered_force_N", "mean_rendered_force_in_contact_N", "saturation_activations",
           "contact_samples"]


def shrink_csv(src, dst, every, max_time):
    with open(src, newline="") as fin, open(dst, "w", newline="") as fout:
        rows = csv.reader(fin)
        out = csv.writer(fout, lineterminator="\n")
        out.writerow(next(rows))
        for i, row in enumerate(rows):
            if max_time is not None and float(row[0]) > max_time:
                break
            if i % every:
                continue
            out.writerow([f"{float(c):.5f}".rstrip("0").rstrip(".") if "." in c else c
                          for c in row] if every > 1 else row)


def stroke_breaks(trace):
    with open(trace, newline="") as f:
        times = [float(r["t"]) for r in csv.DictReader(f)]
    return sum(1 for a, b in zip(times, times[1:]) if b - a > 0.0015)


def quartiles(values):
    values = sorted(values)
    def q(p):
        pos = p * (len(values) - 1)
        lo = int(pos)
        hi = min(lo + 1, len(values) - 1)
        return values[lo] + (pos - lo) * (values[hi] - values[lo])
    return {"median": q(0.5), "q1": q(0.25), "q3": q(0.75), "iqr": q(0.75) - q(0.25),
            "min": values[0], "max": values[-1], "n": len(values)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("src")
    ap.add_argument("out")
    ap.add_argument("--log-every", type=int, default=1)
    ap.add_argument("--trace-every", type=int, default=1)
    ap.add_argument("--max-time", type=float)
    ap.add_argument("--version", default="0.1.0")
    a = ap.parse_args()
    stems = sorted(os.listdir(os.path.join(a.src, "trials")))
    rows = []
    for stem in stems:
        seeds = sorted(int(d.split("-")[1]) for d in os.listdir(os.path.join(a.src, "trials", stem)))
        for trial, seed in enumerate(seeds):
            rel = os.path.join("trials", stem, f"seed-{seed}")
            src, dst = os.path.join(a.src, rel), os.path.join(a.out, rel)
            os.makedirs(dst, exist_ok=True)
            shrink_csv(os.path.join(src, "log.csv"), os.path.join(dst, "log.csv"), a.log_every,
                       a.max_time)
            shrink_csv(os.path.join(src, "trace.csv"), os.path.join(dst, "trace.csv"),
                       a.trace_every, a.max_time)
            with open(os.path.join(src, "metrics.json")) as f:
                m = json.load(f)
            with open(os.path.join(dst, "metrics.json"), "w") as f:
                json.dump(m, f, indent=2)
            m["hw_stroke_breaks"] = stroke_breaks(os.path.join(src, "trace.csv"))
            rows.append({"scenario": stem, "trial": trial, "seed": seed, "outcome": m["outcome"],
                         **{k: m.get(k, "") for k in METRICS + ["hw_stroke_breaks"]}})
    columns = ["scenario", "trial", "seed", "outcome"] + METRICS + ["hw_stroke_breaks"]
    with open(os.path.join(a.out, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, columns, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    summary = {"batch": {"scenarios": stems, "trials": max(r["trial"] for r in rows) + 1,
                         "base_seed": 1, "shard": None, "jobs": 1, "version": a.version},
               "scenarios": {}}
    for stem in stems:
        mine = [r for r in rows if r["scenario"] == stem]
        outcomes = {k: sum(r["outcome"] == k for r in mine)
                    for k in ["success", "safety_stop", "chalk_broken", "interrupted", "error"]}
        first = next((i + 1 for i, r in enumerate(mine) if r["outcome"] == "success"), None)
        ok = outcomes["success"]
        summary["scenarios"][stem] = {
            "trials": len(mine), "outcomes": outcomes,
            "attempts": {"to_first_success": first,
                         "mean_per_success": len(mine) / ok if ok else None,
                         "success_rate": ok / len(mine)},
            "metrics": {k: quartiles([float(r[k]) for r in mine if r[k] != ""])
                        for k in METRICS + ["hw_stroke_breaks"]}}
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)


if __name__ == "__main__":
    main()
