"""Reading ``apitrace dump`` text into calls, for trace_traffic.py.

``apitrace dump --color=never --multiline=false`` text (or a .trace file, dumped through
``apitrace dump``) -> a list of ``Call(no, name, args, ret)``; only the calls the model looks
at (INTERESTING) get their arguments parsed.  Also the GL enum names the tool needs and the
small value helpers (enum, as_list, as_bool, as_int, mask_bits, attachment_point).
Python 3 standard library only.
"""

import collections
import re
import subprocess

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
