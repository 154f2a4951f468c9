#!/usr/bin/env python3
"""Per-frame DRAM traffic of a tile-based GPU, from an apitrace trace of jcf-render.

An independent checker: it reads only the GL call stream (``apitrace dump`` text of a
trace made with ``apitrace trace --api egl``), never the project's C++ code or bundles.
Python 3 standard library only.

Usage
    trace_traffic.py TRACE [--json]            TRACE: a .trace file or an ``apitrace dump`` text
    trace_traffic.py --render [--json] -- [JCF_RENDER] ARGS...
                     traces the given jcf-render command in a temp dir, then the same

Files
    gl_dump.py     reading ``apitrace dump`` text into calls (Call, read_calls, value helpers)
    tile_model.py  the GL state and the tile-based costing rules (Model; the rules are stated
                   in its docstring)
    frames.py      which calls are the measured frame (the "upload" and "period" splits)
    trace_traffic.py (this file)  analyse, the table, tracing jcf-render, the command line
"""

import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

_HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, _HERE)  # the sibling modules, whatever the cwd
if __name__ == "__main__":
    sys.dont_write_bytecode = True  # no __pycache__ beside the tool

# The names below are re-exported: trace_traffic stays the tool's importable API.
from gl_dump import (  # noqa: E402,F401
    GL_BITS, GL_ENUMS, INTERESTING, Call, as_bool, as_int, as_list, attachment_point, dump_trace,
    enum, mask_bits, parse_dump, parse_line, parse_value, read_calls)
from tile_model import (  # noqa: E402,F401
    BYTES_PER_TEXEL, DEFAULT_BYTES, UNSIZED, AttState, Framebuffer, Image, Model, RenderPass,
    bytes_per_texel)
from frames import (  # noqa: E402,F401
    FRAME_START_CALL, UPLOAD_CALL, WORK_CALL, frame_range, split_frames_period,
    split_frames_upload)


def mb(x):
    return x / 1e6


# --------------------------------------------------------------------------------------------
# Analysis.

def analyse(source, split="upload", expect_frames=None):
    """source: trace path, dump text path, dump text, or lines.  -> result dict."""
    calls = source if isinstance(source, list) and (not source or isinstance(source[0], Call)) \
        else read_calls(source)
    start, end, nframes, used, note = frame_range(calls, split, expect_frames)
    m = Model()
    for i, c in enumerate(calls):
        if i == start:
            m.end_pass("frame start", c.no)  # discarded: not costing yet
            m.costing = True
        if i == end:
            m.end_pass("end of frame", c.no)
            m.costing = False
        m.call(c)
    if m.costing:
        m.end_pass("end of frame", calls[-1].no if calls else 0)
        m.costing = False
    # the glReadPixels ending the frame: info (costing was off when it was replayed)
    readbacks = []
    if end < len(calls):
        c = calls[end]
        a = c.args
        readbacks.append({"call": c.no, "width": as_int(a.get("width")),
                          "height": as_int(a.get("height")), "format": enum(a.get("format")),
                          "type": enum(a.get("type")),
                          "bytes": as_int(a.get("width")) * as_int(a.get("height")) * 4})
    totals = {
        "load": sum(p["load"] for p in m.passes),
        "store": sum(p["store"] for p in m.passes),
        "resolveRead": sum(b["resolveRead"] for b in m.blits),
        "resolveWrite": sum(b["resolveWrite"] for b in m.blits),
        "textureRead": sum(p["textureRead"] for p in m.passes),
    }
    totals["bytesPerFrame"] = sum(totals.values())
    info = dict(m.info)
    info["readPixels"] = info.get("readPixels", []) + readbacks
    return {
        "renderPasses": m.passes,
        "blits": m.blits,
        "totals": totals,
        "totalsMB": {k: round(mb(v), 3) for k, v in totals.items()},
        "renderPassCount": len(m.passes),
        "blitCount": len(m.blits),
        "frame": {"firstCall": calls[start].no if start < len(calls) else None,
                  "lastCall": calls[end - 1].no if 0 < end <= len(calls) else None,
                  "framesFound": nframes, "split": used, "note": note},
        "info": info,
        "warnings": m.warnings,
    }


def _short_image(a):
    s = "%-7s %-15s %4dx%-4d %-22s" % (a.get("attachment", ""), a.get("image", ""),
                                      a.get("width") or 0, a.get("height") or 0,
                                      a.get("format", "?"))
    s += " x%-2d" % a.get("samples", 1) if a.get("samples", 1) > 1 else "    "
    return s + " %8.3f MB" % mb(a.get("bytes", 0))


def format_table(r):
    out = []
    fr = r["frame"]
    out.append("frame: calls %s..%s (%d frame(s) in the trace, %s split)%s" % (
        fr["firstCall"], fr["lastCall"], fr["framesFound"], fr["split"],
        ("; " + fr["note"]) if fr["note"] else ""))
    out.append("")
    out.append("render passes (MB = 1e6 bytes)")
    out.append("%-3s %-4s %5s %6s %7s %9s %9s %9s   %s" % (
        "#", "fbo", "draws", "clears", "call", "load MB", "store MB", "tex MB", "ended by"))
    for p in r["renderPasses"]:
        out.append("%-3d %-4d %5d %6d %7d %9.3f %9.3f %9.3f   %s (call %s)" % (
            p["index"], p["fbo"], p["draws"], p["clears"], p["firstCall"], mb(p["load"]),
            mb(p["store"]), mb(p["textureRead"]), p["endedBy"], p["endCall"]))
        for a in p["attachments"]:
            out.append("      %s  %-6s %-6s first: %s" % (
                _short_image(a), "load" if a.get("loaded") else "-",
                "store" if a.get("stored") else "-", a.get("firstOp")))
        for t in p["textures"]:
            out.append("      %-7s %-15s %4sx%-4s %-22s     %8.3f MB  texture read" % (
                "sampled", "texture %d" % t["texture"], t["width"], t["height"], t["format"],
                mb(t["bytes"])))
    if r["blits"]:
        out.append("")
        out.append("blits:")
        for b in r["blits"]:
            out.append("  call %d  fbo %d -> %d  %s  read %.3f MB  write %.3f MB" % (
                b["call"], b["readFbo"], b["drawFbo"], "|".join(b["mask"]),
                mb(b["resolveRead"]), mb(b["resolveWrite"])))
            for x in b["src"]:
                out.append("      read  " + _short_image(x))
            for x in b["dst"]:
                out.append("      write " + _short_image(x))
    t = r["totals"]
    out.append("")
    out.append("render passes: %d   blits: %d" % (r["renderPassCount"], len(r["blits"])))
    for k in ("load", "store", "resolveRead", "resolveWrite", "textureRead", "bytesPerFrame"):
        out.append("  %-14s %10.3f MB" % (k, mb(t[k])))
    info = r["info"]
    for rp in info.get("readPixels", []):
        out.append("info: glReadPixels call %d %dx%d %s/%s (%.3f MB, app read-back, not counted)"
                   % (rp["call"], rp["width"], rp["height"], rp["format"], rp["type"],
                      mb(rp["bytes"])))
    for k in ("finishFlush", "copyTex", "generateMipmap", "textureUploads"):
        if info.get(k):
            out.append("info: %d %s in the frame (not counted)" % (len(info[k]), k))
    if info.get("bufferUploads"):
        out.append("info: %d buffer upload(s) in the frame, %.3f MB (not counted)" % (
            len(info["bufferUploads"]), mb(sum(u["size"] for u in info["bufferUploads"]))))
    if info.get("invalidations"):
        out.append("info: %d glInvalidate*Framebuffer call(s) in the frame"
                   % len(info["invalidations"]))
    for w in r["warnings"]:
        out.append("warning: " + w)
    return "\n".join(out)


# --------------------------------------------------------------------------------------------
# Tracing jcf-render.

DEFAULT_RENDERER = "build/bin/jcf-render"


def frames_arg(args):
    for i, a in enumerate(args):
        if a == "--frames" and i + 1 < len(args):
            try:
                return int(args[i + 1])
            except ValueError:
                return None
        if a.startswith("--frames="):
            try:
                return int(a.split("=", 1)[1])
            except ValueError:
                return None
    return 1


def trace_render(args, keep_trace=None):
    """Run `apitrace trace --api egl` on jcf-render ARGS in a temp dir -> (trace path, tmpdir)."""
    if not args or args[0].startswith("-"):
        args = [DEFAULT_RENDERER] + list(args)
    args = list(args)
    args[0] = os.path.abspath(args[0]) if os.path.exists(args[0]) else args[0]
    tmp = tempfile.mkdtemp(prefix="trace_traffic.")
    if "-o" not in args and not any(a.startswith("--output") for a in args):
        args += ["-o", os.path.join(tmp, "out.png")]
    trace = keep_trace or os.path.join(tmp, "render.trace")
    if os.path.exists(trace):
        os.remove(trace)
    cmd = ["apitrace", "trace", "--api", "egl", "-o", trace, "--"] + args
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, errors="replace")
    if p.returncode != 0 or not os.path.exists(trace):
        err = "\n".join(l for l in p.stderr.splitlines() if not l.startswith("apitrace: "))
        raise RuntimeError("traced command failed (%d): %s\n%s\n%s" % (
            p.returncode, " ".join(shlex.quote(a) for a in cmd), p.stdout.strip(), err.strip()))
    return trace, tmp


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    render_args = None
    if "--" in argv:
        k = argv.index("--")
        argv, render_args = argv[:k], argv[k + 1:]
    ap = argparse.ArgumentParser(
        description="Per-frame DRAM traffic of a tile-based GPU from an apitrace of jcf-render "
                    "(rules: see the module docstring / README.md).")
    ap.add_argument("trace", nargs="?", help="a .trace file or an `apitrace dump` text file")
    ap.add_argument("--json", action="store_true", help="print JSON instead of the table")
    ap.add_argument("--render", action="store_true",
                    help="trace the jcf-render command given after `--` first")
    ap.add_argument("--keep-trace", metavar="PATH", help="with --render: write the trace here")
    ap.add_argument("--split", choices=("upload", "period", "whole"), default="upload",
                    help="how frames are told apart (default: upload)")
    ap.add_argument("--frames", type=int, default=None,
                    help="frames in the trace, if known (checks the split; --render takes it "
                         "from jcf-render's --frames)")
    ns = ap.parse_args(argv)
    t0 = time.time()
    tmp = None
    try:
        if ns.render:
            if not render_args:
                ap.error("--render needs the jcf-render arguments after --")
            expect = ns.frames or frames_arg(render_args)
            trace, tmp = trace_render(render_args, ns.keep_trace)
        else:
            if not ns.trace:
                ap.error("give a TRACE (or --render -- ARGS...)")
            trace, expect = ns.trace, ns.frames
        t1 = time.time()
        r = analyse(trace, ns.split, expect)
        t2 = time.time()
        r["timing"] = {"traceSeconds": round(t1 - t0, 2), "analysisSeconds": round(t2 - t1, 2)}
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    if ns.json:
        json.dump(r, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        print(format_table(r))
        print("(trace %.1f s, dump + analysis %.1f s)" % (r["timing"]["traceSeconds"],
                                                          r["timing"]["analysisSeconds"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
