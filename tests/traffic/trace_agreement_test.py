#!/usr/bin/env python3
"""The budget report's DRAM traffic against the traced frame (issue 25).

For the paper configs (on the mid-range profile) and a sample of the property test's random
configs (on es3-minimum, which has the same 1920x1080 reference and 4x MSAA and refuses almost
none of them): jcfc compiles each and reports `frame.bytesPerFrame`
(compiler/budget/src/traffic.cpp);
jcf-render draws the bundle at the profile's reference resolution under apitrace, and
tools/trace_traffic computes the frame's bytes from the GL calls alone, by the same tile-based
rules. The two must agree within 15 %.

Usage: trace_agreement_test.py JCFC JCF_RENDER JCF_GENERATE SOURCE_DIR [SEEDS]
"""
import json
import os
import subprocess
import sys
import tempfile

TOLERANCE = 0.15
MOLECULE = "/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml"
PAPER = ["advertisement", "education", "future", "scientific"]
DEFAULT_SEEDS = "1,2,3,4,5,6,7,8,9,10,11,12"


def compile_report(jcfc, config, profile, work):
    bundle = os.path.join(work, "b.bundle")
    report = os.path.join(work, "r.json")
    for path in (bundle, report):
        if os.path.exists(path):
            os.remove(path)
    p = subprocess.run([jcfc, "compile", config, "-o", bundle, "--quiet", "--no-cache",
                        "--profile", profile, "--report", report],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode == 1 and "over budget" in p.stderr and os.path.exists(report):
        return None, None  # no bundle to trace
    if p.returncode != 0 or not os.path.exists(bundle):
        raise RuntimeError("jcfc failed (%d) on %s:\n%s" % (p.returncode, config, p.stderr))
    with open(report) as f:
        frame = json.load(f)["frame"]
    return bundle, frame


def traced_bytes(tool, renderer, bundle, work):
    p = subprocess.run([sys.executable, tool, "--render", "--json", "--", renderer, "--bundle",
                        bundle, "--molecule", MOLECULE, "-o", os.path.join(work, "out.png"),
                        "--size", "1920x1080", "--frames", "2"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        raise RuntimeError("trace_traffic failed:\n" + p.stderr)
    return json.loads(p.stdout)["totals"]


def main():
    if len(sys.argv) not in (5, 6):
        print(__doc__)
        return 2
    jcfc, renderer, generate, source = sys.argv[1:5]
    seeds = (sys.argv[5] if len(sys.argv) == 6 else DEFAULT_SEEDS).split(",")
    tool = os.path.join(source, "tools", "trace_traffic", "trace_traffic.py")
    failures = []
    with tempfile.TemporaryDirectory(prefix="trace_agreement.") as work:
        configs = [(name, os.path.join(source, "configs", name + ".json"), "mid-range")
                   for name in PAPER]
        for seed in seeds:
            path = os.path.join(work, "seed%s.json" % seed)
            with open(path, "w") as f:
                f.write(subprocess.run([generate, seed], check=True, stdout=subprocess.PIPE,
                                       universal_newlines=True).stdout)
            configs.append(("seed " + seed, path, "es3-minimum"))
        checked = 0
        for name, config, profile in configs:
            bundle, frame = compile_report(jcfc, config, profile, work)
            if bundle is None:
                print("%-14s over budget on %s: no bundle to trace" % (name, profile))
                continue
            checked += 1
            traced = traced_bytes(tool, renderer, bundle, work)
            model, trace = frame["bytesPerFrame"], traced["bytesPerFrame"]
            error = abs(model - trace) / trace if trace > 0 else float(model != trace)
            verdict = "ok" if error <= TOLERANCE else "DISAGREE"
            print("%-14s report %8.1f MB  trace %8.1f MB  (%+.1f %%)  %s" %
                  (name, model / 1e6, trace / 1e6, 100 * (model - trace) / max(trace, 1), verdict))
            if error > TOLERANCE:
                failures.append(name)
                print("  report by kind:", {k: round(v / 1e6, 2) for k, v in frame["bytes"].items()})
                print("  trace by kind: ", {k: round(v / 1e6, 2) for k, v in traced.items()})
    if checked < len(PAPER) + len(seeds) // 2:
        print("only %d of %d configs could be traced" % (checked, len(PAPER) + len(seeds)))
        return 1
    if failures:
        print("the report and the trace disagree by more than %d %% on: %s" %
              (100 * TOLERANCE, ", ".join(failures)))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
