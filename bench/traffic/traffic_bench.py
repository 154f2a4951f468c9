#!/usr/bin/env python3
"""Memory traffic of the paper styles, before and after render-pass planning (issue 25).

Per style on C60 at 1920x1080: the bytes per frame traced with apitrace
(tools/trace_traffic), the render passes and blits, the llvmpipe frame time (jcf-render
--stats, mean of N frames; the before and after renderers alternate in one run, since the
machine is shared and noisy), and the report's frame-rate estimate on each profile.
Writes bench/results/traffic.json and bench/results/traffic.md.

Usage: traffic_bench.py SOURCE_DIR JCFC JCF_RENDER [--before-render PATH --before-bundles DIR]
                        [--frames N] [--rounds N]
"before" is the renderer and bundles of commit 64f788e (scripts/bench-traffic builds them);
without them the committed bench/results/traffic_before.json stands for the before traffic.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

STYLES = ["advertisement", "education", "future", "scientific"]
PROFILES = ["mid-range", "low-end", "es3-minimum"]
MOLECULE = "/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml"
SIZE = "1920x1080"


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, **kw).stdout


def traced(tool, renderer, bundle, work):
    out = run([sys.executable, tool, "--render", "--json", "--", renderer, "--bundle", bundle,
               "--molecule", MOLECULE, "-o", os.path.join(work, "t.png"), "--size", SIZE,
               "--frames", "2"])
    d = json.loads(out)
    return {"bytesPerFrame": d["totals"]["bytesPerFrame"], "totals": d["totals"],
            "renderPasses": d["renderPassCount"], "blits": d["blitCount"]}


def frame_ms(renderer, bundle, frames, work):
    out = run([renderer, "--bundle", bundle, "--molecule", MOLECULE, "-o",
               os.path.join(work, "f.png"), "--size", SIZE, "--frames", str(frames), "--stats"])
    m = re.search(r"frame time ([0-9.]+) ms", out)
    if not m:
        raise RuntimeError("no mean frame time in jcf-render --stats output:\n" + out)
    return float(m.group(1))


def report(jcfc, config, profile, work):
    path = os.path.join(work, "r.json")
    subprocess.run([jcfc, "compile", config, "-o", os.path.join(work, "r.bundle"), "--quiet",
                    "--profile", profile, "--report", path], check=False,
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    with open(path) as f:
        frame = json.load(f)["frame"]
    return {"bytesPerFrame": frame["bytesPerFrame"], "fps": frame["fps"],
            "cyclesPerPixel": frame["cyclesPerPixel"]}


def median(values):
    v = sorted(values)
    return v[len(v) // 2]


def markdown(results, before_source):
    mb = lambda b: "%.1f" % (b / 1e6)
    lines = [
        "# Memory traffic of the paper styles (issue 25)",
        "",
        "C60 at 1920x1080 with the mid-range profile's 4x MSAA; bytes per frame traced with "
        "Debian's apitrace and costed by `tools/trace_traffic` (tile-based rules: "
        "`docs/budget.md` \"Memory traffic\"); MB = 1e6 bytes. llvmpipe time: `jcf-render "
        "--stats` mean frame time, median of the rounds, before and after alternating in one "
        "run on this 2-core machine (a CPU rasterizer: it has no tile memory, so the time shows "
        "the cost of the extra prepass and the saved passes, not the bandwidth). Written by "
        "`scripts/bench-traffic`.",
        "",
        "Before: " + before_source + ".",
        "",
        "| style | before: render passes + blits | before MB/frame | after: render passes + blits "
        "| after MB/frame | after / before | llvmpipe ms before | llvmpipe ms after |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for s in STYLES:
        r = results[s]
        b, a = r["before"], r["after"]
        lines.append("| %s | %s + %s | %s | %s + %s | %s | %.0f %% | %s | %s |" % (
            s, b["renderPasses"], b["blits"], mb(b["bytesPerFrame"]), a["renderPasses"],
            a["blits"], mb(a["bytesPerFrame"]), 100 * a["bytesPerFrame"] / b["bytesPerFrame"],
            "%.0f" % r["msBefore"] if r.get("msBefore") else "-",
            "%.0f" % r["msAfter"] if r.get("msAfter") else "-"))
    lines += ["", "After, by kind (MB per frame, traced):", "",
              "| style | load | store | resolve read | resolve write | texture read |",
              "|---|---|---|---|---|---|"]
    for s in STYLES:
        t = results[s]["after"]["totals"]
        lines.append("| %s | %s | %s | %s | %s | %s |" % (
            s, mb(t["load"]), mb(t["store"]), mb(t["resolveRead"]), mb(t["resolveWrite"]),
            mb(t["textureRead"])))
    lines += ["", "The report's frame-rate estimate (the lower of cycles and bandwidth) on each "
              "profile, at its reference resolution and MSAA choice:", "",
              "| style | " + " | ".join(PROFILES) + " |", "|---|" + "---|" * len(PROFILES)]
    for s in STYLES:
        cells = []
        for p in PROFILES:
            f = results[s]["profiles"][p]
            cells.append("%.0f fps (cycles %.0f, bandwidth %.0f; %s MB)" % (
                f["fps"]["estimate"], f["fps"]["alu"], f["fps"]["bandwidth"],
                mb(f["bytesPerFrame"])))
        lines.append("| %s | %s |" % (s, " | ".join(cells)))
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("source")
    ap.add_argument("jcfc")
    ap.add_argument("render")
    ap.add_argument("--before-render")
    ap.add_argument("--before-bundles")
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()
    tool = os.path.join(a.source, "tools", "trace_traffic", "trace_traffic.py")
    results = {}
    with open(os.path.join(a.source, "bench", "results", "traffic_before.json")) as f:
        committed_before = json.load(f)
    before_source = ("traced from the committed `bench/results/traffic_before.json` "
                     "(renderer and bundles of commit 64f788e)")
    with tempfile.TemporaryDirectory(prefix="traffic_bench.") as work:
        for s in STYLES:
            config = os.path.join(a.source, "configs", s + ".json")
            bundle = os.path.join(work, s + ".bundle")
            run([a.jcfc, "compile", config, "-o", bundle, "--quiet", "--profile", "mid-range"])
            r = {"after": traced(tool, a.render, bundle, work), "profiles": {}}
            if a.before_render:
                old = os.path.join(a.before_bundles, s + ".bundle")
                r["before"] = traced(tool, a.before_render, old, work)
                before_source = "traced now with the renderer and bundles of commit 64f788e"
                times_before, times_after = [], []
                for _ in range(a.rounds):
                    times_before.append(frame_ms(a.before_render, old, a.frames, work))
                    times_after.append(frame_ms(a.render, bundle, a.frames, work))
                r["msBefore"], r["msAfter"] = median(times_before), median(times_after)
            else:
                b = committed_before[s]
                r["before"] = {"bytesPerFrame": b["bytes"]["bytesPerFrame"],
                               "renderPasses": b["renderPasses"], "blits": b["blits"]}
            for p in PROFILES:
                r["profiles"][p] = report(a.jcfc, config, p, work)
            results[s] = r
            print("%-14s before %7.1f MB  after %7.1f MB" % (
                s, r["before"]["bytesPerFrame"] / 1e6, r["after"]["bytesPerFrame"] / 1e6))
    out = os.path.join(a.source, "bench", "results")
    with open(os.path.join(out, "traffic.json"), "w") as f:
        json.dump(results, f, indent=2, sort_keys=True)
        f.write("\n")
    with open(os.path.join(out, "traffic.md"), "w") as f:
        f.write(markdown(results, before_source))
    return 0


if __name__ == "__main__":
    sys.exit(main())
