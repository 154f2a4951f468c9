"""The GL state and the tile-based costing rules, for trace_traffic.py.

Model replays calls (gl_dump.Call) for state and costs the render passes, blits and texture
reads of the calls it is told are the frame (frames.py decides which those are).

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

import collections
import re

from gl_dump import as_bool, as_int, as_list, attachment_point, enum, mask_bits

# --------------------------------------------------------------------------------------------
# Bytes per texel / sample.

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


def bytes_per_texel(fmt, fmt2=None, typ=None):
    if fmt in BYTES_PER_TEXEL:
        return BYTES_PER_TEXEL[fmt], True
    if (fmt2, typ) in UNSIZED:
        return UNSIZED[(fmt2, typ)], True
    return DEFAULT_BYTES, False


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
