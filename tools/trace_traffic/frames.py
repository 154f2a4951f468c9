"""Which calls are the measured frame, for trace_traffic.py.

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
"""

import re

from gl_dump import as_int, enum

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
