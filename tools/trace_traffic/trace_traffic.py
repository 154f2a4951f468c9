#!/usr/bin/env python3
"""Per-frame DRAM traffic of a tile-based GPU, from an apitrace trace of jcf-render.

An independent checker: it reads only the GL call stream (``apitrace dump`` text of a
trace made with ``apitrace trace --api egl``), never the project's C++ code or bundles.
Python 3 standard library only.

Usage
    trace_traffic.py TRACE [--json]            TRACE: a .trace file or an ``apitrace dump`` text
    trace_traffic.py --render [--json] -- [JCF_RENDER] ARGS...
                     traces the given jcf-render command in a temp dir, then the same

Which calls form "the frame"
    The tool measures ONE frame, the LAST one of the trace.  jcf-render starts every frame by
    uploading its instance buffers (glBufferData(GL_ARRAY_BUFFER, ...)) and then runs its
    passes.  Frame boundary ("upload" split, the default): a glBufferData / glBufferSubData /
    glMapBufferRange on GL_ARRAY_BUFFER that comes after at least one clear/draw/blit of the
    current frame (or after the frame's glReadPixels) arms a boundary; the next
    glBindFramebuffer / clear / draw / blit starts the new frame.  The first frame starts at
    call 0 (set-up calls cost nothing: they only build state).  The last frame ends at its
    first glReadPixels (the app's read-back) or at the end of the trace.  Fallback
    ("period" split, used automatically when --frames N is known and the upload split does
    not find N frames, or with --split period): the last frame is the shortest tail of the
    sequence of frame-relevant calls (framebuffer binds, clears, draws, blits, invalidations,
    masks, texture binds, programs) that repeats immediately before itself.
    All calls before the frame are replayed for state (object sizes, formats, sample counts,
    attachments, bindings, masks, which images hold undefined contents) but cost nothing.

Bytes per texel / sample
    GL_RGBA8, GL_SRGB8_ALPHA8, GL_DEPTH_COMPONENT24, GL_DEPTH24_STENCIL8,
    GL_DEPTH_COMPONENT32F, GL_R32F, GL_RG16F: 4;  GL_R8: 1;  GL_RG8, GL_DEPTH_COMPONENT16,
    GL_R16F: 2;  GL_RGBA16F: 8;  GL_RGB8 / GL_SRGB8: 4 (assumed padded to 4 bytes in memory).
    (A few more sized formats are in BYTES_PER_TEXEL; an unknown one counts 4 and is reported.)
    Size of an image = w * h * bytes * samples (samples = 1 for non-multisampled textures;
    textures: level 0 only).

Rules (the spec)
    State: textures (glTexStorage2D / glTexImage2D level 0), renderbuffers
    (glRenderbufferStorage[Multisample]), framebuffers (colour0..N and depth attachments,
    texture or renderbuffer; GL_DEPTH_STENCIL_ATTACHMENT counts as the depth attachment),
    GL_DRAW_FRAMEBUFFER / GL_READ_FRAMEBUFFER bindings (GL_FRAMEBUFFER sets both),
    glDrawBuffers / glReadBuffer per framebuffer, glColorMask, glDepthMask, GL_DEPTH_TEST,
    GL_SCISSOR_TEST, texture bindings per unit (glActiveTexture + glBindTexture).

    Render pass: a maximal run of clears and draws (glClear, glClearBuffer*, glDraw*) into one
    draw framebuffer.  Ended by binding a different draw framebuffer (a rebind of the same id
    does not end it), glBlitFramebuffer, glReadPixels, glFinish, glFlush, glCopyTex*, or the
    end of the frame (also, as a robustness extension: changing an attachment of the open
    pass's framebuffer, deleting it, eglMakeCurrent / eglSwapBuffers).  A bind followed by no
    clear/draw makes no pass.

    Load: every attachment the pass can touch (for a draw: the colour attachments named by
    glDrawBuffers -- COLOR_ATTACHMENT0 if glDrawBuffers was never called on that framebuffer
    -- and the depth attachment; for a clear: the buffers it clears) is loaded in full at the
    start of the pass, UNLESS (a) the first thing the pass does to it is a full clear
    (glClear with its bit, or glClearBuffer* of that draw buffer / GL_DEPTH /
    GL_DEPTH_STENCIL, with all four colour channels on for colour, depth mask on for depth, and
    GL_SCISSOR_TEST off), or (b) its contents are undefined when the pass first touches it:
    glInvalidateFramebuffer, or glInvalidateSubFramebuffer covering the whole image, after its
    last write (clear, draw, blit) and not written since.  A clear with glColorMask partly on
    is a partial clear: the attachment is loaded (and stored).  A clear whose mask is fully
    off (colour mask all off, or depth mask off for depth) does nothing.

    Store: every attachment the pass wrote (cleared, or drawn: colour when a draw ran with the
    colour mask not all off; depth when a draw ran with GL_DEPTH_TEST on and depth mask on)
    is stored in full at the end of the pass, UNLESS glInvalidateFramebuffer (or a whole
    glInvalidateSubFramebuffer) named it after its last write, while the pass was open.
    An attachment the pass never wrote is not stored.

    glBlitFramebuffer: its own step, not a render pass.  "Resolve read": the read
    framebuffer's source image (colour: the glReadBuffer attachment, default
    COLOR_ATTACHMENT0; depth for GL_DEPTH_BUFFER_BIT) in full, w*h*bytes*samples.  "Resolve
    write": each destination image of the draw framebuffer (its draw buffers for colour; the
    depth attachment for depth), w*h*bytes*samples each.  Both are scaled by the blitted
    rectangle's share of the image when it is not the whole image (jcf-render always blits
    whole images).  A blit makes the destination's contents defined again.

    Texture reads: within one render pass every distinct texture bound (any unit, any
    target) at the time of any of its draws counts once, in full (level 0, w*h*bytes).
    Counted per render pass, not per draw (a tile pass's texture cache fetches it once) and
    not per frame (each pass fetches it again).

    glReadPixels (the app's read-back), glCopyTex*, buffer and texture uploads: not counted,
    listed as info.

    bytesPerFrame = load + store + resolveRead + resolveWrite + textureRead.
    MB = 1e6 bytes.
"""

import argparse
import collections
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# --------------------------------------------------------------------------------------------
# GL enums the tool needs, for dumps that print a value as a number.

GL_ENUMS = {
    0x0000: "GL_NONE",
    0x0001: "GL_TRUE",
    0x0DE1: "GL_TEXTURE_2D",
    0x806F: "GL_TEXTURE_3D",
    0x8C1A: "GL_TEXTURE_2D_ARRAY",
    0x8513: "GL_TEXTURE_CUBE_MAP",
    0x9100: "GL_TEXTURE_2D_MULTISAMPLE",
    0x8D40: "GL_FRAMEBUFFER",
    0x8CA8: "GL_READ_FRAMEBUFFER",
    0x8CA9: "GL_DRAW_FRAMEBUFFER",
    0x8D41: "GL_RENDERBUFFER",
    0x8D00: "GL_DEPTH_ATTACHMENT",
    0x8D20: "GL_STENCIL_ATTACHMENT",
    0x821A: "GL_DEPTH_STENCIL_ATTACHMENT",
    0x1800: "GL_COLOR",
    0x1801: "GL_DEPTH",
    0x1802: "GL_STENCIL",
    0x84F9: "GL_DEPTH_STENCIL",
    0x0405: "GL_BACK",
    0x0B71: "GL_DEPTH_TEST",
    0x0C11: "GL_SCISSOR_TEST",
    0x8892: "GL_ARRAY_BUFFER",
    0x8893: "GL_ELEMENT_ARRAY_BUFFER",
    0x8058: "GL_RGBA8",
    0x8C43: "GL_SRGB8_ALPHA8",
    0x81A5: "GL_DEPTH_COMPONENT16",
    0x81A6: "GL_DEPTH_COMPONENT24",
    0x8CAC: "GL_DEPTH_COMPONENT32F",
    0x88F0: "GL_DEPTH24_STENCIL8",
    0x8CAD: "GL_DEPTH32F_STENCIL8",
    0x822E: "GL_R32F",
    0x822F: "GL_RG16F",
    0x8229: "GL_R8",
    0x822B: "GL_RG8",
    0x822D: "GL_R16F",
    0x881A: "GL_RGBA16F",
    0x8814: "GL_RGBA32F",
    0x8230: "GL_RG32F",
    0x8051: "GL_RGB8",
    0x8C41: "GL_SRGB8",
    0x8059: "GL_RGB10_A2",
    0x8C3A: "GL_R11F_G11F_B10F",
    0x881B: "GL_RGB16F",
    0x8D62: "GL_RGB565",
    0x8056: "GL_RGBA4",
    0x8057: "GL_RGB5_A1",
    0x1908: "GL_RGBA",
    0x1907: "GL_RGB",
    0x1401: "GL_UNSIGNED_BYTE",
}
for _i in range(32):
    GL_ENUMS[0x8CE0 + _i] = "GL_COLOR_ATTACHMENT%d" % _i
    GL_ENUMS[0x84C0 + _i] = "GL_TEXTURE%d" % _i
GL_BITS = {0x4000: "GL_COLOR_BUFFER_BIT", 0x0100: "GL_DEPTH_BUFFER_BIT",
           0x0400: "GL_STENCIL_BUFFER_BIT"}

BYTES_PER_TEXEL = {
    "GL_RGBA8": 4, "GL_SRGB8_ALPHA8": 4, "GL_DEPTH_COMPONENT24": 4, "GL_DEPTH24_STENCIL8": 4,
    "GL_DEPTH_COMPONENT32F": 4, "GL_R32F": 4, "GL_RG16F": 4,
    "GL_R8": 1,
    "GL_RG8": 2, "GL_DEPTH_COMPONENT16": 2, "GL_R16F": 2,
    "GL_RGBA16F": 8,
    "GL_RGB8": 4, "GL_SRGB8": 4,  # padded to 4 bytes per texel in memory
    # beyond the spec's list, for robustness:
    "GL_RGB10_A2": 4, "GL_R11F_G11F_B10F": 4, "GL_RGB16F": 8, "GL_RGBA32F": 16,
    "GL_RG32F": 8, "GL_RGB565": 2, "GL_RGBA4": 2, "GL_RGB5_A1": 2,
    "GL_DEPTH32F_STENCIL8": 8, "GL_R32UI": 4, "GL_R32I": 4, "GL_RGBA8UI": 4, "GL_R8UI": 1,
    "GL_R16UI": 2, "GL_RG16UI": 4, "GL_RGBA16UI": 8, "GL_RGBA32UI": 16,
}
UNSIZED = {  # glTexImage2D with an unsized internal format: (format, type) -> bytes
    ("GL_RGBA", "GL_UNSIGNED_BYTE"): 4, ("GL_RGB", "GL_UNSIGNED_BYTE"): 4,
    ("GL_LUMINANCE", "GL_UNSIGNED_BYTE"): 1, ("GL_ALPHA", "GL_UNSIGNED_BYTE"): 1,
    ("GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE"): 2,
}
DEFAULT_BYTES = 4

# --------------------------------------------------------------------------------------------
# Parsing `apitrace dump` text.

Call = collections.namedtuple("Call", "no name args ret")

_CALL_RE = re.compile(r"^(\d+)\s+(?:\[[^\]]*\]\s+)?([A-Za-z_][A-Za-z0-9_]*)\(")

# Calls the model looks at; everything else is skipped before its arguments are parsed.
INTERESTING = re.compile(
    r"^(gl(BindFramebuffer|BindRenderbuffer|BindTexture|ActiveTexture|TexStorage\w*|TexImage[23]D"
    r"|TexSubImage\w*|RenderbufferStorage\w*|FramebufferTexture\w*|FramebufferRenderbuffer"
    r"|DrawBuffers\w*|ReadBuffer|Clear|ClearBuffer\w*|Draw(Arrays|Elements|RangeElements)\w*"
    r"|InvalidateFramebuffer|InvalidateSubFramebuffer|BlitFramebuffer|ReadPixels|Finish|Flush"
    r"|CopyTex\w*|ColorMask|DepthMask|Enable|Disable|BufferData|BufferSubData|MapBufferRange"
    r"|UseProgram|GenerateMipmap|DeleteTextures|DeleteRenderbuffers|DeleteFramebuffers"
    r"|BindBuffer|Viewport|Scissor)"
    r"|egl(MakeCurrent|SwapBuffers))$")


def _split_top(s, sep=","):
    """Split s at sep where not nested in (), {}, [] or a string."""
    out, depth, cur, i, n = [], 0, [], 0, len(s)
    while i < n:
        c = s[i]
        if c == '"':
            j = i + 1
            while j < n and s[j] != '"':
                j += 2 if s[j] == "\\" else 1
            cur.append(s[i:j + 1])
            i = j + 1
            continue
        if c in "({[":
            depth += 1
        elif c in ")}]":
            depth -= 1
        if c == sep and depth == 0:
            out.append("".join(cur).strip())
            cur = []
        else:
            cur.append(c)
        i += 1
    tail = "".join(cur).strip()
    if tail or out:
        out.append(tail)
    return out


def _matching_paren(s, start):
    """Index of the ')' closing the '(' at s[start], or -1."""
    depth, i, n = 0, start, len(s)
    while i < n:
        c = s[i]
        if c == '"':
            i += 1
            while i < n and s[i] != '"':
                i += 2 if s[i] == "\\" else 1
        elif c in "({[":
            depth += 1
        elif c in ")}]":
            depth -= 1
            if depth == 0:
                return i
        i += 1
    return -1


_INT_RE = re.compile(r"^-?\d+$")
_HEX_RE = re.compile(r"^0x[0-9a-fA-F]+$")
_FLOAT_RE = re.compile(r"^-?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-?(inf|nan)$")


def parse_value(v):
    """An apitrace dump value -> Python: int, float, str (enum / other), list, None."""
    v = v.strip()
    if not v:
        return None
    if v.startswith("&"):  # pointer to one value: glDrawBuffers(n = 1, bufs = &GL_NONE)
        return parse_value(v[1:])
    if v.startswith("{") and v.endswith("}"):
        inner = v[1:-1].strip()
        if not inner:
            return []
        items = _split_top(inner)
        # structs print as {name = value, ...}: keep the values
        return [parse_value(x.split(" = ", 1)[1] if re.match(r"^\w+ = ", x) else x)
                for x in items]
    if v == "NULL":
        return None
    if _INT_RE.match(v):
        return int(v)
    if _HEX_RE.match(v):
        return int(v, 16)
    if _FLOAT_RE.match(v):
        return float(v)
    return v


def parse_line(line):
    """One dump line -> Call, or None (comments, continuation lines, unparsable lines).

    Only calls matching INTERESTING get their arguments parsed; others come back with
    args None (cheap)."""
    m = _CALL_RE.match(line)
    if not m:
        return None
    no, name = int(m.group(1)), m.group(2)
    if not INTERESTING.match(name):
        return Call(no, name, None, None)
    open_i = m.end() - 1
    close_i = _matching_paren(line, open_i)
    if close_i < 0:
        return None
    args = collections.OrderedDict()
    for k, item in enumerate(_split_top(line[open_i + 1:close_i])):
        mm = re.match(r"^([A-Za-z_]\w*) = (.*)$", item, re.S)
        if mm:
            args[mm.group(1)] = parse_value(mm.group(2))
        else:
            args["arg%d" % k] = parse_value(item)
    ret = None
    rest = line[close_i + 1:].strip()
    if rest.startswith("= "):
        ret = parse_value(rest[2:].split(" //", 1)[0])
    return Call(no, name, args, ret)


def parse_dump(lines):
    """Stream of dump lines -> stream of Calls (interesting ones with parsed args)."""
    for line in lines:
        c = parse_line(line.rstrip("\n"))
        if c is not None:
            yield c


def dump_trace(trace_path):
    """Stream the `apitrace dump` of a .trace file, line by line."""
    cmd = ["apitrace", "dump", "--color=never", "--multiline=false", "--call-nos=true",
           "--arg-names=true", trace_path]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            universal_newlines=True, errors="replace", bufsize=1 << 20)
    try:
        for line in proc.stdout:
            yield line
    finally:
        proc.stdout.close()
        err = proc.stderr.read()
        proc.stderr.close()
        rc = proc.wait()
        if rc != 0:
            raise RuntimeError("apitrace dump failed (%d): %s" % (rc, err.strip()))


def read_calls(source):
    """source: a .trace path, a dump text path, dump text (a str with newlines), or an
    iterable of lines -> list of Calls.

    Only interesting calls are kept (everything else is dropped as it streams past)."""
    if isinstance(source, str) and "\n" not in source:
        with open(source, "rb") as f:
            head = f.read(4096)
        is_text = b"\0" not in head and (re.search(rb"^\d+ \w+\(", head, re.M) or
                                          head.startswith(b"//"))
        if is_text:
            with open(source, "r", errors="replace") as f:
                return [c for c in parse_dump(f) if c.args is not None]
        return [c for c in parse_dump(dump_trace(source)) if c.args is not None]
    if isinstance(source, bytes):
        source = source.decode("utf-8", "replace")
    if isinstance(source, str):
        source = source.splitlines()
    return [c for c in parse_dump(source) if c.args is not None]


# --------------------------------------------------------------------------------------------
# Value helpers.

def enum(v):
    if isinstance(v, int):
        return GL_ENUMS.get(v, v)
    if isinstance(v, list) and len(v) == 1:
        return enum(v[0])
    return v


def as_list(v):
    if v is None:
        return []
    if isinstance(v, list):
        return v
    return [v]


def as_bool(v):
    if isinstance(v, str):
        return v.upper() in ("GL_TRUE", "TRUE", "1")
    return bool(v)


def as_int(v, default=0):
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return int(v)
    return default


def mask_bits(v):
    """glClear / glBlitFramebuffer mask -> set of bit names."""
    if isinstance(v, int):
        return {name for bit, name in GL_BITS.items() if v & bit}
    if isinstance(v, str):
        out = set()
        for part in v.split("|"):
            part = part.strip()
            if _INT_RE.match(part) or _HEX_RE.match(part):
                out |= mask_bits(int(part, 0))
            elif part:
                out.add(part)
        return out
    return set()


def attachment_point(v):
    """GL_COLOR_ATTACHMENTi -> 'COLORi', GL_DEPTH[_STENCIL]_ATTACHMENT -> 'DEPTH',
    GL_STENCIL_ATTACHMENT -> 'STENCIL', GL_NONE -> None; default-framebuffer names too."""
    v = enum(v)
    if not isinstance(v, str):
        return None
    m = re.match(r"^GL_COLOR_ATTACHMENT(\d+)$", v)
    if m:
        return "COLOR" + m.group(1)
    if v in ("GL_DEPTH_ATTACHMENT", "GL_DEPTH_STENCIL_ATTACHMENT", "GL_DEPTH"):
        return "DEPTH"
    if v in ("GL_STENCIL_ATTACHMENT", "GL_STENCIL"):
        return "STENCIL"
    if v in ("GL_BACK", "GL_COLOR", "GL_FRONT"):
        return "COLOR0"
    return None


def bytes_per_texel(fmt, fmt2=None, typ=None):
    if fmt in BYTES_PER_TEXEL:
        return BYTES_PER_TEXEL[fmt], True
    if (fmt2, typ) in UNSIZED:
        return UNSIZED[(fmt2, typ)], True
    return DEFAULT_BYTES, False


def mb(x):
    return x / 1e6


# --------------------------------------------------------------------------------------------
# The model.

class Image(object):
    __slots__ = ("kind", "id", "w", "h", "depth", "fmt", "samples", "bpt", "known")

    def __init__(self, kind, id_, w, h, fmt, samples=1, depth=1, bpt=None, known=True):
        self.kind, self.id, self.w, self.h, self.depth = kind, id_, w, h, depth
        self.fmt, self.samples = fmt, max(1, samples)
        self.bpt, self.known = bpt, known

    @property
    def key(self):
        return (self.kind, self.id)

    @property
    def bytes(self):
        return self.w * self.h * self.depth * self.bpt * self.samples

    def describe(self):
        return {"image": "%s %d" % ("texture" if self.kind == "tex" else "renderbuffer", self.id),
                "width": self.w, "height": self.h, "format": self.fmt,
                "samples": self.samples, "bytes": self.bytes}


class Framebuffer(object):
    def __init__(self, id_):
        self.id = id_
        self.attachments = {}     # point -> (kind, id)
        self.draw_buffers = None  # None: glDrawBuffers never called -> ['COLOR0']
        self.read_buffer = "COLOR0"

    def colour_points(self):
        if self.draw_buffers is None:
            return ["COLOR0"]
        return [p for p in self.draw_buffers if p is not None]


class AttState(object):
    __slots__ = ("point", "key", "first_op", "undefined_at_first", "written", "invalidated")

    def __init__(self, point, key):
        self.point, self.key = point, key
        self.first_op = None            # 'fullclear', 'partialclear', 'draw'
        self.undefined_at_first = False
        self.written = False
        self.invalidated = False


class RenderPass(object):
    def __init__(self, index, fbo, first_call):
        self.index, self.fbo, self.first_call, self.last_call = index, fbo, first_call, first_call
        self.draws = 0
        self.clears = 0
        self.atts = collections.OrderedDict()  # point -> AttState
        self.textures = collections.OrderedDict()  # texture id -> None (ordered set)
        self.end_reason = None
        self.end_call = None
        self.result = None


class Model(object):
    """Replays calls for state; costs the calls of [frame_start, frame_end)."""

    def __init__(self):
        self.images = {}                 # (kind, id) -> Image
        self.fbos = {0: Framebuffer(0)}
        self.draw_fbo = 0
        self.read_fbo = 0
        self.rb_binding = 0
        self.active_unit = 0
        self.tex_bindings = {}           # (unit, target) -> texture id
        self.colour_mask = (True, True, True, True)
        self.depth_mask = True
        self.depth_test = False
        self.scissor = False
        self.undefined = set()           # image keys whose contents are undefined
        self.pass_ = None
        self.costing = False
        self.passes, self.blits, self.info = [], [], collections.defaultdict(list)
        self.warnings = []
        self._warned = set()

    # -- helpers ---------------------------------------------------------------------------
    def warn(self, msg):
        if msg not in self._warned:
            self._warned.add(msg)
            self.warnings.append(msg)

    def fbo(self, id_):
        if id_ not in self.fbos:
            self.fbos[id_] = Framebuffer(id_)
        return self.fbos[id_]

    def target_fbo(self, target):
        t = enum(target)
        return self.fbo(self.read_fbo if t == "GL_READ_FRAMEBUFFER" else self.draw_fbo)

    def image_of(self, fbo, point):
        key = fbo.attachments.get(point)
        if key is None:
            return None
        img = self.images.get(key)
        if img is None:
            self.warn("%s %d attached to framebuffer %d has no known storage (counted 0)"
                      % ("texture" if key[0] == "tex" else "renderbuffer", key[1], fbo.id))
        return img

    def bound_texture(self, target):
        target = enum(target)
        if isinstance(target, str) and target.startswith("GL_TEXTURE_CUBE_MAP_"):
            target = "GL_TEXTURE_CUBE_MAP"
        return self.tex_bindings.get((self.active_unit, target), 0)

    def colour_on(self):
        return any(self.colour_mask)

    def colour_full(self):
        return all(self.colour_mask)

    # -- render passes ---------------------------------------------------------------------
    def end_pass(self, reason, call_no):
        p = self.pass_
        if p is None:
            return
        self.pass_ = None
        p.end_reason, p.end_call = reason, call_no
        attachments, load, store = [], 0, 0
        for point, a in p.atts.items():
            img = self.images.get(a.key)
            loaded = a.first_op != "fullclear" and not a.undefined_at_first
            stored = a.written and not a.invalidated
            if a.written:
                if a.invalidated:
                    self.undefined.add(a.key)
                else:
                    self.undefined.discard(a.key)
            size = img.bytes if img else 0
            load += size if loaded else 0
            store += size if stored else 0
            d = img.describe() if img else {"image": "%s %d" % a.key, "bytes": 0}
            d.update({"attachment": point, "firstOp": a.first_op, "loaded": loaded,
                      "stored": stored, "written": a.written, "invalidated": a.invalidated,
                      "undefinedAtFirstUse": a.undefined_at_first})
            attachments.append(d)
        textures, tex_bytes = [], 0
        for tid in p.textures:
            img = self.images.get(("tex", tid))
            if img is None:
                self.warn("texture %d bound at a draw has no known storage (counted 0)" % tid)
            b = img.bytes if img else 0
            tex_bytes += b
            textures.append({"texture": tid, "bytes": b,
                             "width": img.w if img else None, "height": img.h if img else None,
                             "format": img.fmt if img else None})
        if p.fbo == 0 and not p.atts:
            self.warn("render pass into the default framebuffer (sizes unknown, counted 0)")
        p.result = {
            "index": p.index, "fbo": p.fbo, "draws": p.draws, "clears": p.clears,
            "firstCall": p.first_call, "lastCall": p.last_call, "endedBy": reason,
            "endCall": call_no, "attachments": attachments, "load": load, "store": store,
            "textures": textures, "textureRead": tex_bytes,
        }
        if self.costing:
            p.result["index"] = len(self.passes)
            self.passes.append(p.result)

    def open_pass(self, call_no):
        if self.pass_ is not None and self.pass_.fbo != self.draw_fbo:
            self.end_pass("bind", call_no)
        if self.pass_ is None:
            self.pass_ = RenderPass(len(self.passes), self.draw_fbo, call_no)
        self.pass_.last_call = call_no
        return self.pass_

    def touch(self, p, point, op, writes):
        """op: 'fullclear' / 'partialclear' / 'draw'."""
        fbo = self.fbo(p.fbo)
        key = fbo.attachments.get(point)
        if key is None:
            return
        a = p.atts.get(point)
        if a is None or a.key != key:
            a = AttState(point, key)
            p.atts[point] = a
        if a.first_op is None:
            a.first_op = op
            a.undefined_at_first = key in self.undefined
        if writes:
            a.written = True
            a.invalidated = False
            self.undefined.discard(key)

    # -- the calls -------------------------------------------------------------------------
    def call(self, c):
        h = getattr(self, "_" + c.name, None)
        if h is None:
            if c.name.startswith("glDraw") and not c.name.startswith("glDrawBuffers"):
                h = self._draw
            elif c.name.startswith("glCopyTex"):
                h = self._copy
            else:
                return
        try:
            h(c)
        except (KeyError, IndexError, TypeError, ValueError, AttributeError) as e:
            self.warn("call %d %s not understood (%s: %s)" % (c.no, c.name,
                                                              type(e).__name__, e))

    def _glBindFramebuffer(self, c):
        t = enum(c.args.get("target"))
        fid = as_int(c.args.get("framebuffer"))
        if t in ("GL_FRAMEBUFFER", "GL_DRAW_FRAMEBUFFER"):
            if self.pass_ is not None and self.pass_.fbo != fid:
                self.end_pass("bind", c.no)
            self.draw_fbo = fid
        if t in ("GL_FRAMEBUFFER", "GL_READ_FRAMEBUFFER"):
            self.read_fbo = fid
        self.fbo(fid)

    def _glBindRenderbuffer(self, c):
        self.rb_binding = as_int(c.args.get("renderbuffer"))

    def _glActiveTexture(self, c):
        t = enum(c.args.get("texture"))
        m = re.match(r"^GL_TEXTURE(\d+)$", str(t))
        self.active_unit = int(m.group(1)) if m else as_int(t) - 0x84C0

    def _glBindTexture(self, c):
        self.tex_bindings[(self.active_unit, enum(c.args.get("target")))] = \
            as_int(c.args.get("texture"))

    def _set_texture(self, target, w, h, fmt, samples=1, depth=1, fmt2=None, typ=None):
        tid = self.bound_texture(target)
        if not tid:
            return
        faces = 6 if enum(target) == "GL_TEXTURE_CUBE_MAP" else 1
        bpt, known = bytes_per_texel(fmt, fmt2, typ)
        if not known:
            self.warn("unknown internal format %s: counted %d bytes per texel" % (fmt, bpt))
        self.images[("tex", tid)] = Image("tex", tid, w, h, fmt, samples, depth * faces, bpt,
                                          known)

    def _glTexStorage2D(self, c):
        a = c.args
        self._set_texture(a["target"], as_int(a["width"]), as_int(a["height"]),
                          enum(a["internalformat"]))

    def _glTexStorage2DMultisample(self, c):
        a = c.args
        self._set_texture(a["target"], as_int(a["width"]), as_int(a["height"]),
                          enum(a["internalformat"]), samples=as_int(a.get("samples"), 1))

    def _glTexStorage3D(self, c):
        a = c.args
        self._set_texture(a["target"], as_int(a["width"]), as_int(a["height"]),
                          enum(a["internalformat"]), depth=as_int(a.get("depth"), 1))

    def _glTexImage2D(self, c):
        a = c.args
        if as_int(a.get("level")) != 0:
            return
        t = enum(a["target"])
        if isinstance(t, str) and t.startswith("GL_TEXTURE_CUBE_MAP_"):
            if t != "GL_TEXTURE_CUBE_MAP_POSITIVE_X":
                return
            t = "GL_TEXTURE_CUBE_MAP"
        self._set_texture(t, as_int(a["width"]), as_int(a["height"]),
                          enum(a["internalformat"]), fmt2=enum(a.get("format")),
                          typ=enum(a.get("type")))

    def _glTexImage3D(self, c):
        a = c.args
        if as_int(a.get("level")) != 0:
            return
        self._set_texture(a["target"], as_int(a["width"]), as_int(a["height"]),
                          enum(a["internalformat"]), depth=as_int(a.get("depth"), 1),
                          fmt2=enum(a.get("format")), typ=enum(a.get("type")))

    def _glTexSubImage2D(self, c):
        if self.costing:
            a = c.args
            self.info["textureUploads"].append(
                {"call": c.no, "texture": self.bound_texture(a.get("target")),
                 "width": as_int(a.get("width")), "height": as_int(a.get("height"))})

    _glTexSubImage3D = _glTexSubImage2D

    def _glGenerateMipmap(self, c):
        if self.costing:
            self.info["generateMipmap"].append(
                {"call": c.no, "texture": self.bound_texture(c.args.get("target"))})

    def _glRenderbufferStorageMultisample(self, c):
        a = c.args
        rid = self.rb_binding
        if not rid:
            return
        fmt = enum(a["internalformat"])
        bpt, known = bytes_per_texel(fmt)
        if not known:
            self.warn("unknown internal format %s: counted %d bytes per sample" % (fmt, bpt))
        self.images[("rb", rid)] = Image("rb", rid, as_int(a["width"]), as_int(a["height"]),
                                         fmt, as_int(a.get("samples"), 1), 1, bpt, known)

    _glRenderbufferStorage = _glRenderbufferStorageMultisample

    def _attach(self, c, point, key):
        fbo = self.target_fbo(c.args.get("target"))
        if point is None:
            return
        if self.pass_ is not None and self.pass_.fbo == fbo.id and \
                fbo.attachments.get(point) != key:
            self.end_pass("attachment change", c.no)
        if key is None:
            fbo.attachments.pop(point, None)
        else:
            fbo.attachments[point] = key

    def _glFramebufferTexture2D(self, c):
        tid = as_int(c.args.get("texture"))
        self._attach(c, attachment_point(c.args.get("attachment")), ("tex", tid) if tid else None)

    _glFramebufferTexture = _glFramebufferTexture2D
    _glFramebufferTextureLayer = _glFramebufferTexture2D

    def _glFramebufferRenderbuffer(self, c):
        rid = as_int(c.args.get("renderbuffer"))
        self._attach(c, attachment_point(c.args.get("attachment")), ("rb", rid) if rid else None)

    def _glDrawBuffers(self, c):
        bufs = [attachment_point(b) for b in as_list(c.args.get("bufs"))]
        fbo = self.fbo(self.draw_fbo)
        fbo.draw_buffers = bufs

    def _glReadBuffer(self, c):
        self.fbo(self.read_fbo).read_buffer = attachment_point(c.args.get("mode", c.args.get("src")))

    def _glColorMask(self, c):
        a = c.args
        self.colour_mask = tuple(as_bool(a[k]) for k in ("red", "green", "blue", "alpha")) \
            if "red" in a else tuple(as_bool(v) for v in list(a.values())[:4])

    def _glDepthMask(self, c):
        self.depth_mask = as_bool(list(c.args.values())[0])

    def _enable(self, c, on):
        cap = enum(c.args.get("cap"))
        if cap == "GL_DEPTH_TEST":
            self.depth_test = on
        elif cap == "GL_SCISSOR_TEST":
            self.scissor = on

    def _glEnable(self, c):
        self._enable(c, True)

    def _glDisable(self, c):
        self._enable(c, False)

    def _glClear(self, c):
        bits = mask_bits(c.args.get("mask"))
        p = None
        fbo = self.fbo(self.draw_fbo)
        if "GL_COLOR_BUFFER_BIT" in bits and self.colour_on():
            p = p or self.open_pass(c.no)
            op = "fullclear" if self.colour_full() and not self.scissor else "partialclear"
            for point in fbo.colour_points():
                self.touch(p, point, op, True)
        if "GL_DEPTH_BUFFER_BIT" in bits and self.depth_mask:
            p = p or self.open_pass(c.no)
            self.touch(p, "DEPTH", "partialclear" if self.scissor else "fullclear", True)
        if p is None and bits:
            p = self.open_pass(c.no)  # a clear that clears nothing still is a clear
        if p is not None:
            p.clears += 1

    def _clear_buffer(self, c):
        buf = enum(c.args.get("buffer"))
        fbo = self.fbo(self.draw_fbo)
        p = self.open_pass(c.no)
        p.clears += 1
        if buf == "GL_COLOR":
            i = as_int(c.args.get("drawbuffer"))
            pts = ["COLOR0"] if fbo.draw_buffers is None else fbo.draw_buffers
            point = pts[i] if 0 <= i < len(pts) else None
            if point is not None and self.colour_on():
                op = "fullclear" if self.colour_full() and not self.scissor else "partialclear"
                self.touch(p, point, op, True)
        elif buf in ("GL_DEPTH", "GL_DEPTH_STENCIL"):
            if self.depth_mask:
                self.touch(p, "DEPTH", "partialclear" if self.scissor else "fullclear", True)

    _glClearBufferfv = _clear_buffer
    _glClearBufferiv = _clear_buffer
    _glClearBufferuiv = _clear_buffer
    _glClearBufferfi = _clear_buffer

    def _draw(self, c):
        p = self.open_pass(c.no)
        p.draws += 1
        fbo = self.fbo(self.draw_fbo)
        for point in fbo.colour_points():
            self.touch(p, point, "draw", self.colour_on())
        self.touch(p, "DEPTH", "draw", self.depth_test and self.depth_mask)
        for (unit, target), tid in sorted(self.tex_bindings.items(), key=str):
            if tid:
                p.textures[tid] = None

    def _invalidate(self, c, rect):
        fbo = self.target_fbo(c.args.get("target"))
        points = [attachment_point(x) for x in as_list(c.args.get("attachments"))]
        for point in points:
            if point is None:
                continue
            key = fbo.attachments.get(point)
            if key is None:
                continue
            if rect is not None:
                img = self.images.get(key)
                x, y, w, h = rect
                if img is None or not (x <= 0 and y <= 0 and x + w >= img.w and y + h >= img.h):
                    continue  # a part of the image: contents stay defined
            self.undefined.add(key)
            if self.pass_ is not None:
                for a in self.pass_.atts.values():
                    if a.key == key:
                        a.invalidated = True
        if self.costing:
            self.info["invalidations"].append(
                {"call": c.no, "fbo": fbo.id, "attachments": [p for p in points if p]})

    def _glInvalidateFramebuffer(self, c):
        self._invalidate(c, None)

    def _glInvalidateSubFramebuffer(self, c):
        a = c.args
        self._invalidate(c, (as_int(a.get("x")), as_int(a.get("y")), as_int(a.get("width")),
                             as_int(a.get("height"))))

    def _glBlitFramebuffer(self, c):
        self.end_pass("blit", c.no)
        a = c.args
        bits = mask_bits(a.get("mask"))
        rf, df = self.fbo(self.read_fbo), self.fbo(self.draw_fbo)
        sw = abs(as_int(a.get("srcX1")) - as_int(a.get("srcX0")))
        sh = abs(as_int(a.get("srcY1")) - as_int(a.get("srcY0")))
        dw = abs(as_int(a.get("dstX1")) - as_int(a.get("dstX0")))
        dh = abs(as_int(a.get("dstY1")) - as_int(a.get("dstY0")))

        def share(img, w, h):
            return min(1.0, float(min(w, img.w) * min(h, img.h)) / (img.w * img.h)) \
                if img.w and img.h else 0.0

        reads, writes, read_b, write_b = [], [], 0, 0
        pairs = []
        if "GL_COLOR_BUFFER_BIT" in bits:
            pairs.append((rf.read_buffer, df.colour_points()))
        if "GL_DEPTH_BUFFER_BIT" in bits or "GL_STENCIL_BUFFER_BIT" in bits:
            pairs.append(("DEPTH", ["DEPTH"]))
        for src_point, dst_points in pairs:
            src = self.image_of(rf, src_point) if src_point else None
            if src is not None:
                b = int(round(src.bytes * share(src, sw, sh)))
                read_b += b
                d = src.describe()
                d.update({"attachment": src_point, "fbo": rf.id, "read": b})
                reads.append(d)
            for dp in dst_points:
                dst = self.image_of(df, dp)
                if dst is None:
                    continue
                b = int(round(dst.bytes * share(dst, dw, dh)))
                write_b += b
                self.undefined.discard(dst.key)
                d = dst.describe()
                d.update({"attachment": dp, "fbo": df.id, "written": b})
                writes.append(d)
        if self.costing:
            self.blits.append({"call": c.no, "readFbo": rf.id, "drawFbo": df.id,
                               "mask": sorted(bits), "filter": a.get("filter"),
                               "src": reads, "dst": writes,
                               "resolveRead": read_b, "resolveWrite": write_b})

    def _glReadPixels(self, c):
        self.end_pass("glReadPixels", c.no)
        if self.costing:
            a = c.args
            w, h = as_int(a.get("width")), as_int(a.get("height"))
            fmt, typ = enum(a.get("format")), enum(a.get("type"))
            self.info["readPixels"].append({
                "call": c.no, "fbo": self.read_fbo, "width": w, "height": h, "format": fmt,
                "type": typ, "bytes": w * h * (4 if (fmt, typ) == ("GL_RGBA", "GL_UNSIGNED_BYTE")
                                               else bytes_per_texel(fmt, fmt, typ)[0])})

    def _glFinish(self, c):
        self.end_pass(c.name, c.no)
        if self.costing:
            self.info["finishFlush"].append({"call": c.no, "name": c.name})

    _glFlush = _glFinish

    def _copy(self, c):
        self.end_pass(c.name, c.no)
        if self.costing:
            self.info["copyTex"].append({"call": c.no, "name": c.name})

    def _eglMakeCurrent(self, c):
        self.end_pass(c.name, c.no)

    _eglSwapBuffers = _eglMakeCurrent

    def _glDeleteFramebuffers(self, c):
        for fid in as_list(c.args.get("framebuffers")):
            fid = as_int(fid)
            if not fid:
                continue
            if self.pass_ is not None and self.pass_.fbo == fid:
                self.end_pass("delete", c.no)
            self.fbos.pop(fid, None)
            if self.draw_fbo == fid:
                self.draw_fbo = 0
            if self.read_fbo == fid:
                self.read_fbo = 0

    def _glDeleteTextures(self, c):
        for tid in as_list(c.args.get("textures")):
            tid = as_int(tid)
            self.images.pop(("tex", tid), None)
            self.undefined.discard(("tex", tid))
            for k, v in list(self.tex_bindings.items()):
                if v == tid:
                    self.tex_bindings[k] = 0

    def _glDeleteRenderbuffers(self, c):
        for rid in as_list(c.args.get("renderbuffers")):
            rid = as_int(rid)
            self.images.pop(("rb", rid), None)
            self.undefined.discard(("rb", rid))

    def _glBufferData(self, c):
        if self.costing:
            self.info["bufferUploads"].append(
                {"call": c.no, "name": c.name, "target": enum(c.args.get("target")),
                 "size": as_int(c.args.get("size"))})

    _glBufferSubData = _glBufferData


# --------------------------------------------------------------------------------------------
# Frames.

FRAME_START_CALL = re.compile(r"^gl(BindFramebuffer|Clear|ClearBuffer\w*|BlitFramebuffer"
                              r"|Draw(Arrays|Elements|RangeElements)\w*)$")
WORK_CALL = re.compile(r"^gl(Clear|ClearBuffer\w*|BlitFramebuffer"
                       r"|Draw(Arrays|Elements|RangeElements)\w*)$")
UPLOAD_CALL = ("glBufferData", "glBufferSubData", "glMapBufferRange")


def split_frames_upload(calls):
    """Frame start indices into calls (see the module docstring, "upload" split)."""
    starts, work, armed, ended = [0], False, False, False
    for i, c in enumerate(calls):
        n = c.name
        if n in UPLOAD_CALL and enum(c.args.get("target")) == "GL_ARRAY_BUFFER":
            if work or ended:
                armed = True
        elif armed and FRAME_START_CALL.match(n):
            starts.append(i)
            armed, work, ended = False, False, False
        if WORK_CALL.match(n):
            work = True
        elif n == "glReadPixels" and work:
            ended = True
    return starts


def split_frames_period(calls):
    """Frame start indices from the repetition of the work (clears, draws, blits, each with
    the draw framebuffer it goes to): the last frame's work is the shortest tail of that
    sequence that also occurs immediately before itself; each frame starts at the first
    glBindFramebuffer / clear / draw / blit after the previous frame's last work call."""
    end = len(calls)
    rp = [i for i, c in enumerate(calls) if c.name == "glReadPixels"]
    if rp:
        end = rp[-1]
    work, draw_fbo = [], 0
    for i in range(end):
        c = calls[i]
        if c.name == "glBindFramebuffer":
            if enum(c.args.get("target")) in ("GL_FRAMEBUFFER", "GL_DRAW_FRAMEBUFFER"):
                draw_fbo = as_int(c.args.get("framebuffer"))
        elif WORK_CALL.match(c.name):
            args = tuple(sorted((k, repr(v)) for k, v in c.args.items()
                                if k not in ("value", "depth", "stencil", "indices")))
            work.append((i, (c.name, draw_fbo, args)))
    sigs = [w[1] for w in work]
    n = len(sigs)
    for period in range(1, n // 2 + 1):
        if sigs[n - period:] != sigs[n - 2 * period:n - period]:
            continue
        k = n - period  # index into work of the last frame's first work call
        starts = [k]
        while k - period >= 0 and sigs[k - period:k] == sigs[k:k + period]:
            k -= period
            starts.append(k)
        out = []
        for k in sorted(starts):
            if k == 0:
                out.append(0)  # the first frame starts with the trace
                continue
            j = work[k - 1][0] + 1
            while j < end and not FRAME_START_CALL.match(calls[j].name):
                j += 1
            out.append(j)
        return ([0] + out) if out[0] != 0 else out
    return [0]


def frame_range(calls, split="upload", expect_frames=None):
    """(start, end, frame_count, split_used, note) of the last frame."""
    note = None
    used = split
    if split == "whole":
        starts = [0]
    elif split == "period":
        starts = split_frames_period(calls)
    else:
        starts = split_frames_upload(calls)
        if expect_frames and len(starts) != expect_frames:
            alt = split_frames_period(calls)
            note = ("upload split found %d frame(s), %d expected; used the period split (%d)"
                    % (len(starts), expect_frames, len(alt)))
            starts, used = alt, "period"
    start = starts[-1]
    end = len(calls)
    for i in range(start, len(calls)):
        if calls[i].name == "glReadPixels":
            end = i
            break
    return start, end, len(starts), used, note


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
