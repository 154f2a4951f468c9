#!/usr/bin/env python3
"""The costing rules of tools/trace_traffic (tile_model.py), one by one, on small
hand-written `apitrace dump` snippets (the exact text apitrace 11.1's `dump` prints; the
helper only puts the call numbers in front), plus one real dump of jcf-render.

    python3 tests/traffic/trace_rules_test.py
"""

import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ beside the tool
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "trace_traffic"))

import trace_traffic as tt  # noqa: E402

W, H = 100, 50
RGBA8 = W * H * 4           # 20000
DEPTH24 = W * H * 4         # 20000
R8 = W * H * 1              # 5000
MSAA4_RGBA8 = W * H * 4 * 4  # 80000
MSAA4_DEPTH = W * H * 4 * 4  # 80000

# Objects, built the way jcf-render builds its targets:
#   texture 1 RGBA8, texture 2 DEPTH_COMPONENT24, texture 3 RGBA8, texture 4 R8 (glTexImage2D),
#   texture 5 RGBA8; renderbuffer 1 RGBA8 x4, renderbuffer 2 DEPTH24_STENCIL8 x4
#   fbo 1: COLOR0 texture 1 + DEPTH texture 2 (glDrawBuffers COLOR0)
#   fbo 2: COLOR0 texture 3 (glDrawBuffers never called)
#   fbo 3: COLOR0 renderbuffer 1 + DEPTH_STENCIL renderbuffer 2 (multisampled)
#   fbo 4 (read) COLOR0 renderbuffer 1 / fbo 5 (draw) COLOR0 texture 3: a resolve pair
#   fbo 6: COLOR0 texture 5
#   fbo 7: COLOR0 texture 1 + COLOR1 texture 3, glDrawBuffers {COLOR0, COLOR1}
#   fbo 8: DEPTH texture 2 only, glDrawBuffers &GL_NONE (a shadow map)
SETUP = """
eglMakeCurrent(dpy = 0x55eb482271b0, draw = NULL, read = NULL, ctx = 0x55eb48295400) = EGL_TRUE
glGenTextures(n = 1, textures = &1)
glBindTexture(target = GL_TEXTURE_2D, texture = 1)
glTexStorage2D(target = GL_TEXTURE_2D, levels = 1, internalformat = GL_RGBA8, width = 100, height = 50)
glGenTextures(n = 1, textures = &2)
glBindTexture(target = GL_TEXTURE_2D, texture = 2)
glTexStorage2D(target = GL_TEXTURE_2D, levels = 1, internalformat = GL_DEPTH_COMPONENT24, width = 100, height = 50)
glGenTextures(n = 3, textures = {3, 4, 5})
glBindTexture(target = GL_TEXTURE_2D, texture = 3)
glTexStorage2D(target = GL_TEXTURE_2D, levels = 1, internalformat = GL_RGBA8, width = 100, height = 50)
glBindTexture(target = GL_TEXTURE_2D, texture = 4)
glTexImage2D(target = GL_TEXTURE_2D, level = 0, internalformat = GL_R8, width = 100, height = 50, border = 0, format = GL_RED, type = GL_UNSIGNED_BYTE, pixels = blob(5000))
glBindTexture(target = GL_TEXTURE_2D, texture = 5)
glTexStorage2D(target = GL_TEXTURE_2D, levels = 1, internalformat = GL_RGBA8, width = 100, height = 50)
glBindTexture(target = GL_TEXTURE_2D, texture = 0)
glGenRenderbuffers(n = 1, renderbuffers = &1)
glBindRenderbuffer(target = GL_RENDERBUFFER, renderbuffer = 1)
glRenderbufferStorageMultisample(target = GL_RENDERBUFFER, samples = 4, internalformat = GL_RGBA8, width = 100, height = 50)
glGenRenderbuffers(n = 1, renderbuffers = &2)
glBindRenderbuffer(target = GL_RENDERBUFFER, renderbuffer = 2)
glRenderbufferStorageMultisample(target = GL_RENDERBUFFER, samples = 4, internalformat = GL_DEPTH24_STENCIL8, width = 100, height = 50)
glBindRenderbuffer(target = GL_RENDERBUFFER, renderbuffer = 0)
glGenFramebuffers(n = 1, framebuffers = &1)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, textarget = GL_TEXTURE_2D, texture = 1, level = 0)
glDrawBuffers(n = 1, bufs = &GL_COLOR_ATTACHMENT0)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_DEPTH_ATTACHMENT, textarget = GL_TEXTURE_2D, texture = 2, level = 0)
glCheckFramebufferStatus(target = GL_FRAMEBUFFER) = GL_FRAMEBUFFER_COMPLETE
glGenFramebuffers(n = 1, framebuffers = &2)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, textarget = GL_TEXTURE_2D, texture = 3, level = 0)
glGenFramebuffers(n = 1, framebuffers = &3)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 3)
glFramebufferRenderbuffer(target = GL_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, renderbuffertarget = GL_RENDERBUFFER, renderbuffer = 1)
glDrawBuffers(n = 1, bufs = &GL_COLOR_ATTACHMENT0)
glFramebufferRenderbuffer(target = GL_FRAMEBUFFER, attachment = GL_DEPTH_STENCIL_ATTACHMENT, renderbuffertarget = GL_RENDERBUFFER, renderbuffer = 2)
glGenFramebuffers(n = 2, framebuffers = {4, 5})
glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)
glFramebufferRenderbuffer(target = GL_READ_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, renderbuffertarget = GL_RENDERBUFFER, renderbuffer = 1)
glReadBuffer(mode = GL_COLOR_ATTACHMENT0)
glBindFramebuffer(target = GL_DRAW_FRAMEBUFFER, framebuffer = 5)
glFramebufferTexture2D(target = GL_DRAW_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, textarget = GL_TEXTURE_2D, texture = 3, level = 0)
glDrawBuffers(n = 1, bufs = &GL_COLOR_ATTACHMENT0)
glGenFramebuffers(n = 1, framebuffers = &6)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 6)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, textarget = GL_TEXTURE_2D, texture = 5, level = 0)
glDrawBuffers(n = 1, bufs = &GL_COLOR_ATTACHMENT0)
glGenFramebuffers(n = 1, framebuffers = &7)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 7)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, textarget = GL_TEXTURE_2D, texture = 1, level = 0)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT1, textarget = GL_TEXTURE_2D, texture = 3, level = 0)
glDrawBuffers(n = 2, bufs = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1})
glGenFramebuffers(n = 1, framebuffers = &8)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 8)
glDrawBuffers(n = 1, bufs = &GL_NONE)
glReadBuffer(mode = GL_NONE)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_DEPTH_ATTACHMENT, textarget = GL_TEXTURE_2D, texture = 2, level = 0)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 0)
glGenBuffers(n = 5, buffers = {1, 2, 3, 4, 5})
glBindBuffer(target = GL_ARRAY_BUFFER, buffer = 1)
glBufferData(target = GL_ARRAY_BUFFER, size = 32, data = blob(32), usage = GL_STATIC_DRAW)
glBindBuffer(target = GL_ARRAY_BUFFER, buffer = 0)
"""

# jcf-render's frame head: the instance uploads.
UPLOADS = """
glBindBuffer(target = GL_ARRAY_BUFFER, buffer = 4)
glBufferData(target = GL_ARRAY_BUFFER, size = 1200, data = blob(1200), usage = GL_DYNAMIC_DRAW)
glBindBuffer(target = GL_ARRAY_BUFFER, buffer = 5)
glBufferData(target = GL_ARRAY_BUFFER, size = 3240, data = blob(3240), usage = GL_DYNAMIC_DRAW)
glBindBuffer(target = GL_ARRAY_BUFFER, buffer = 0)
"""

READBACK = """
glGenFramebuffers(n = 1, framebuffers = &9)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 9)
glFramebufferTexture2D(target = GL_FRAMEBUFFER, attachment = GL_COLOR_ATTACHMENT0, textarget = GL_TEXTURE_2D, texture = 1, level = 0)
glPixelStorei(pname = GL_PACK_ALIGNMENT, param = 1)
glReadPixels(x = 0, y = 0, width = 100, height = 50, format = GL_RGBA, type = GL_UNSIGNED_BYTE, pixels = 0x7f3ab6c4e010)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 0)
glDeleteFramebuffers(n = 1, framebuffers = &9)
"""

CLEAR_FBO1 = """
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)
glViewport(x = 0, y = 0, width = 100, height = 50)
glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {1, 1, 1, 1})
glDepthMask(flag = GL_TRUE)
glClearBufferfv(buffer = GL_DEPTH, drawbuffer = 0, value = &1)
glEnable(cap = GL_DEPTH_TEST)
glDepthMask(flag = GL_TRUE)
"""

DRAW_ATOMS = "glDrawArraysInstanced(mode = GL_TRIANGLE_STRIP, first = 0, count = 4, instancecount = 60)\n"
DRAW_QUAD = "glDrawArrays(mode = GL_TRIANGLES, first = 0, count = 3)\n"


def dump(*parts):
    """Number the lines like `apitrace dump` (call numbers first, gaps allowed)."""
    lines, no = ['// process.name = "/tmp/before-bin/jcf-render"'], 2
    for part in parts:
        for line in part.strip("\n").splitlines():
            if line.strip():
                lines.append("%d %s" % (no, line))
                no += 1 if no % 7 else 2  # apitrace call numbers have gaps
    return "\n".join(lines) + "\n"


def frame(*body):
    """A trace whose last frame is BODY: set-up, frame 1 (body too), frame 2 (body), read-back."""
    return tt.analyse(dump(SETUP, UPLOADS, *(body + (UPLOADS,) + body + (READBACK,))))


def att(result, pass_index, point):
    for a in result["renderPasses"][pass_index]["attachments"]:
        if a["attachment"] == point:
            return a
    raise AssertionError("pass %d has no %s: %r" % (pass_index, point,
                                                     result["renderPasses"][pass_index]))


class Parser(unittest.TestCase):
    def test_dump_syntax(self):
        c = tt.parse_line("315 glDrawBuffers(n = 1, bufs = &GL_COLOR_ATTACHMENT0)")
        self.assertEqual((c.no, c.name, c.args["bufs"]), (315, "glDrawBuffers",
                                                          "GL_COLOR_ATTACHMENT0"))
        c = tt.parse_line("46 glInvalidateFramebuffer(target = GL_FRAMEBUFFER, numAttachments = 2, "
                          "attachments = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT})")
        self.assertEqual(c.args["attachments"], ["GL_COLOR_ATTACHMENT0", "GL_DEPTH_ATTACHMENT"])
        c = tt.parse_line("32 glClear(mask = GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT)")
        self.assertEqual(tt.mask_bits(c.args["mask"]),
                         {"GL_DEPTH_BUFFER_BIT", "GL_COLOR_BUFFER_BIT"})
        self.assertEqual(tt.mask_bits(16640), {"GL_DEPTH_BUFFER_BIT", "GL_COLOR_BUFFER_BIT"})
        c = tt.parse_line("175 glBindAttribLocation(program = 3, index = 1, name = \"aSphere\") "
                          "// fake")
        self.assertEqual(c.name, "glBindAttribLocation")
        c = tt.parse_line("317 glCheckFramebufferStatus(target = GL_FRAMEBUFFER) = "
                          "GL_FRAMEBUFFER_COMPLETE")
        self.assertEqual(c.name, "glCheckFramebufferStatus")
        # numbers where apitrace knows no name
        c = tt.parse_line("12 glBindFramebuffer(target = 36009, framebuffer = 3)")
        self.assertEqual(tt.enum(c.args["target"]), "GL_DRAW_FRAMEBUFFER")
        c = tt.parse_line("13 glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, "
                          "value = {0.009134059, 0.01161224, 0.01938236, 1})")
        self.assertEqual(c.args["value"], [0.009134059, 0.01161224, 0.01938236, 1])
        self.assertIsNone(tt.parse_line("just a continuation line of a shader"))
        self.assertIsNone(tt.parse_line("// process.name = \"x\""))


class Rules(unittest.TestCase):
    def test_cleared_attachment_is_not_loaded(self):
        r = frame(CLEAR_FBO1, DRAW_ATOMS)
        self.assertEqual(r["renderPassCount"], 1)
        self.assertFalse(att(r, 0, "COLOR0")["loaded"])
        self.assertFalse(att(r, 0, "DEPTH")["loaded"])
        self.assertEqual(r["totals"]["load"], 0)
        self.assertEqual(r["totals"]["store"], RGBA8 + DEPTH24)

    def test_glclear_with_both_bits_is_a_full_clear(self):
        r = frame("""
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)
glClear(mask = GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT)
glEnable(cap = GL_DEPTH_TEST)
""", DRAW_ATOMS)
        self.assertEqual(r["totals"]["load"], 0)
        self.assertEqual(r["totals"]["store"], RGBA8 + DEPTH24)

    def test_uncleared_attachment_is_loaded(self):
        r = frame("""
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)
glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {1, 1, 1, 1})
glEnable(cap = GL_DEPTH_TEST)
glDepthMask(flag = GL_TRUE)
""", DRAW_ATOMS)
        self.assertFalse(att(r, 0, "COLOR0")["loaded"])
        self.assertTrue(att(r, 0, "DEPTH")["loaded"])
        self.assertEqual(r["totals"]["load"], DEPTH24)
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n"
                  "glEnable(cap = GL_DEPTH_TEST)\n", DRAW_ATOMS)
        self.assertEqual(r["totals"]["load"], RGBA8 + DEPTH24)
        self.assertEqual(r["totals"]["store"], RGBA8 + DEPTH24)

    def test_clear_after_a_draw_does_not_save_the_load(self):
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)\n", DRAW_QUAD,
                  "glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {0, 0, 0, 0})\n")
        self.assertEqual(r["totals"]["load"], RGBA8)

    def test_invalidated_after_the_draws_is_not_stored(self):
        r = frame(CLEAR_FBO1, DRAW_ATOMS, """
glInvalidateFramebuffer(target = GL_FRAMEBUFFER, numAttachments = 1, attachments = &GL_DEPTH_ATTACHMENT)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 0)
""")
        self.assertTrue(att(r, 0, "COLOR0")["stored"])
        self.assertFalse(att(r, 0, "DEPTH")["stored"])
        self.assertEqual(r["totals"]["store"], RGBA8)
        # both, as an array
        r = frame(CLEAR_FBO1, DRAW_ATOMS, "glInvalidateFramebuffer(target = GL_DRAW_FRAMEBUFFER, "
                  "numAttachments = 2, attachments = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT})\n")
        self.assertEqual(r["totals"]["store"], 0)

    def test_draw_after_the_invalidate_is_stored(self):
        r = frame(CLEAR_FBO1, DRAW_ATOMS, "glInvalidateFramebuffer(target = GL_FRAMEBUFFER, "
                  "numAttachments = 1, attachments = &GL_DEPTH_ATTACHMENT)\n", DRAW_ATOMS)
        self.assertEqual(r["totals"]["store"], RGBA8 + DEPTH24)

    def test_invalidated_before_the_first_draw_is_not_loaded(self):
        r = frame("""
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)
glInvalidateFramebuffer(target = GL_FRAMEBUFFER, numAttachments = 2, attachments = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT})
glEnable(cap = GL_DEPTH_TEST)
glDepthMask(flag = GL_TRUE)
""", DRAW_ATOMS)
        self.assertEqual(r["totals"]["load"], 0)
        self.assertTrue(att(r, 0, "DEPTH")["undefinedAtFirstUse"])
        self.assertEqual(r["totals"]["store"], RGBA8 + DEPTH24)

    def test_invalidated_at_the_end_of_the_last_pass_that_wrote_it_is_not_loaded(self):
        # frame 1 invalidates the depth after its draws; frame 2 draws without clearing
        body = ("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n"
                "glEnable(cap = GL_DEPTH_TEST)\n", DRAW_ATOMS,
                "glInvalidateFramebuffer(target = GL_FRAMEBUFFER, numAttachments = 1, "
                "attachments = &GL_DEPTH_ATTACHMENT)\n")
        r = frame(*body)
        self.assertTrue(att(r, 0, "COLOR0")["loaded"])
        self.assertFalse(att(r, 0, "DEPTH")["loaded"])
        self.assertFalse(att(r, 0, "DEPTH")["stored"])
        self.assertEqual(r["totals"]["load"], RGBA8)

    def test_partial_sub_invalidate_changes_nothing(self):
        r = frame(CLEAR_FBO1, DRAW_ATOMS, "glInvalidateSubFramebuffer(target = GL_FRAMEBUFFER, "
                  "numAttachments = 1, attachments = &GL_DEPTH_ATTACHMENT, x = 0, y = 0, "
                  "width = 50, height = 50)\n")
        self.assertEqual(r["totals"]["store"], RGBA8 + DEPTH24)
        r = frame(CLEAR_FBO1, DRAW_ATOMS, "glInvalidateSubFramebuffer(target = GL_FRAMEBUFFER, "
                  "numAttachments = 1, attachments = &GL_DEPTH_ATTACHMENT, x = 0, y = 0, "
                  "width = 100, height = 50)\n")
        self.assertEqual(r["totals"]["store"], RGBA8)

    def test_blit_from_4x_msaa_reads_all_samples_and_writes_one(self):
        r = frame("""
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 3)
glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {1, 1, 1, 1})
glDepthMask(flag = GL_TRUE)
glClearBufferfv(buffer = GL_DEPTH, drawbuffer = 0, value = &1)
glEnable(cap = GL_DEPTH_TEST)
""", DRAW_ATOMS, """
glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)
glBindFramebuffer(target = GL_DRAW_FRAMEBUFFER, framebuffer = 5)
glBlitFramebuffer(srcX0 = 0, srcY0 = 0, srcX1 = 100, srcY1 = 50, dstX0 = 0, dstY0 = 0, dstX1 = 100, dstY1 = 50, mask = GL_COLOR_BUFFER_BIT, filter = GL_NEAREST)
""")
        self.assertEqual(len(r["blits"]), 1)
        b = r["blits"][0]
        self.assertEqual(b["resolveRead"], W * H * 4 * 4)
        self.assertEqual(b["resolveWrite"], W * H * 4)
        self.assertEqual(r["totals"]["resolveRead"], MSAA4_RGBA8)
        self.assertEqual(r["totals"]["resolveWrite"], RGBA8)
        self.assertEqual(r["renderPassCount"], 1)  # a blit is no render pass
        self.assertEqual(r["renderPasses"][0]["endedBy"], "bind")  # GL_DRAW_FRAMEBUFFER 5
        self.assertEqual(r["totals"]["store"], MSAA4_RGBA8 + MSAA4_DEPTH)
        self.assertEqual(r["totals"]["bytesPerFrame"],
                         MSAA4_RGBA8 + MSAA4_DEPTH + MSAA4_RGBA8 + RGBA8)

    def test_blit_ends_the_pass(self):
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 5)\n", DRAW_QUAD, """
glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)
glBlitFramebuffer(srcX0 = 0, srcY0 = 0, srcX1 = 100, srcY1 = 50, dstX0 = 0, dstY0 = 0, dstX1 = 100, dstY1 = 50, mask = GL_COLOR_BUFFER_BIT, filter = GL_NEAREST)
""", DRAW_QUAD)
        self.assertEqual(r["renderPassCount"], 2)
        self.assertEqual(r["renderPasses"][0]["endedBy"], "blit")
        self.assertEqual(r["renderPasses"][1]["load"], RGBA8)

    def test_read_framebuffer_invalidate_after_a_resolve(self):
        # the multisampled source, invalidated through GL_READ_FRAMEBUFFER after the blit: the
        # pass that drew it had already stored it; the next frame's pass does not load it
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 3)\n", DRAW_ATOMS, """
glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)
glBindFramebuffer(target = GL_DRAW_FRAMEBUFFER, framebuffer = 5)
glBlitFramebuffer(srcX0 = 0, srcY0 = 0, srcX1 = 100, srcY1 = 50, dstX0 = 0, dstY0 = 0, dstX1 = 100, dstY1 = 50, mask = GL_COLOR_BUFFER_BIT, filter = GL_NEAREST)
glInvalidateFramebuffer(target = GL_READ_FRAMEBUFFER, numAttachments = 1, attachments = &GL_COLOR_ATTACHMENT0)
""")
        self.assertFalse(att(r, 0, "COLOR0")["loaded"])
        self.assertTrue(att(r, 0, "COLOR0")["stored"])
        self.assertTrue(att(r, 0, "DEPTH")["loaded"])  # renderbuffer 2: never invalidated

    def test_blit_of_half_the_image_scales(self):
        r = frame("""
glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)
glBindFramebuffer(target = GL_DRAW_FRAMEBUFFER, framebuffer = 5)
glBlitFramebuffer(srcX0 = 0, srcY0 = 0, srcX1 = 50, srcY1 = 50, dstX0 = 0, dstY0 = 0, dstX1 = 50, dstY1 = 50, mask = GL_COLOR_BUFFER_BIT, filter = GL_NEAREST)
""")
        self.assertEqual(r["totals"]["resolveRead"], MSAA4_RGBA8 // 2)
        self.assertEqual(r["totals"]["resolveWrite"], RGBA8 // 2)

    def test_blit_makes_an_invalidated_destination_defined(self):
        r = frame("""
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)
glInvalidateFramebuffer(target = GL_FRAMEBUFFER, numAttachments = 1, attachments = &GL_COLOR_ATTACHMENT0)
glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)
glBindFramebuffer(target = GL_DRAW_FRAMEBUFFER, framebuffer = 5)
glBlitFramebuffer(srcX0 = 0, srcY0 = 0, srcX1 = 100, srcY1 = 50, dstX0 = 0, dstY0 = 0, dstX1 = 100, dstY1 = 50, mask = GL_COLOR_BUFFER_BIT, filter = GL_NEAREST)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)
""", DRAW_QUAD)
        self.assertTrue(att(r, 0, "COLOR0")["loaded"])  # texture 3: the blit's destination

    def test_two_draws_into_one_framebuffer_are_one_pass(self):
        r = frame(CLEAR_FBO1, DRAW_ATOMS, "glUseProgram(program = 6)\n", DRAW_ATOMS,
                  "glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n", DRAW_QUAD,
                  # binding only the read framebuffer does not end it either
                  "glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)\n", DRAW_QUAD)
        self.assertEqual(r["renderPassCount"], 1)
        self.assertEqual(r["renderPasses"][0]["draws"], 4)
        self.assertEqual(r["renderPasses"][0]["clears"], 2)
        self.assertEqual(r["totals"]["store"], RGBA8 + DEPTH24)

    def test_binding_another_framebuffer_splits_the_pass(self):
        r = frame(CLEAR_FBO1, DRAW_ATOMS,
                  "glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)\n"
                  "glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n", DRAW_ATOMS)
        self.assertEqual(r["renderPassCount"], 2)  # the bind of 2 alone makes no pass
        self.assertEqual([p["fbo"] for p in r["renderPasses"]], [1, 1])
        self.assertEqual(r["renderPasses"][1]["load"], RGBA8 + DEPTH24)
        self.assertEqual(r["totals"]["store"], 2 * (RGBA8 + DEPTH24))
        # the same images behind two framebuffer objects: still two passes
        r = frame("""
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 3)
glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {1, 1, 1, 1})
""", DRAW_ATOMS, "glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 4)\n", DRAW_ATOMS)
        self.assertEqual(r["renderPassCount"], 2)
        self.assertEqual(r["renderPasses"][1]["load"], MSAA4_RGBA8)

    def test_textures_count_once_per_render_pass(self):
        r = frame("""
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)
glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {0, 0, 0, 0})
glActiveTexture(texture = GL_TEXTURE0)
glBindTexture(target = GL_TEXTURE_2D, texture = 4)
glBindSampler(unit = 0, sampler = 1)
glActiveTexture(texture = GL_TEXTURE1)
glBindTexture(target = GL_TEXTURE_2D, texture = 2)
""", DRAW_QUAD, DRAW_QUAD, DRAW_QUAD, """
glActiveTexture(texture = GL_TEXTURE0)
glBindTexture(target = GL_TEXTURE_2D, texture = 0)
glActiveTexture(texture = GL_TEXTURE1)
glBindTexture(target = GL_TEXTURE_2D, texture = 0)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 6)
glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {0, 0, 0, 0})
glActiveTexture(texture = GL_TEXTURE3)
glBindTexture(target = GL_TEXTURE_2D, texture = 4)
""", DRAW_QUAD, DRAW_QUAD, """
glBindTexture(target = GL_TEXTURE_2D, texture = 0)
glActiveTexture(texture = GL_TEXTURE0)
glBindTexture(target = GL_TEXTURE_2D, texture = 3)
glBindTexture(target = GL_TEXTURE_2D, texture = 0)
""")
        self.assertEqual(r["renderPassCount"], 2)
        self.assertEqual(r["renderPasses"][0]["textureRead"], R8 + DEPTH24)   # not 3x
        self.assertEqual([t["texture"] for t in r["renderPasses"][0]["textures"]], [4, 2])
        self.assertEqual(r["renderPasses"][1]["textureRead"], R8)  # again in the next pass
        # texture 3, bound after the last draw, is read by nobody
        self.assertEqual(r["totals"]["textureRead"], R8 + DEPTH24 + R8)

    def test_a_texture_bound_for_one_draw_of_the_pass_counts(self):
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)\n", DRAW_QUAD,
                  "glBindTexture(target = GL_TEXTURE_2D, texture = 5)\n", DRAW_QUAD,
                  "glBindTexture(target = GL_TEXTURE_2D, texture = 4)\n", DRAW_QUAD,
                  "glBindTexture(target = GL_TEXTURE_2D, texture = 5)\n", DRAW_QUAD,
                  "glBindTexture(target = GL_TEXTURE_2D, texture = 0)\n")
        self.assertEqual(r["renderPasses"][0]["textureRead"], RGBA8 + R8)

    def test_partial_clear_loads_the_attachment(self):
        # jcf-render's opaque fix-up after a resolve: alpha := 1
        r = frame("""
glBindFramebuffer(target = GL_READ_FRAMEBUFFER, framebuffer = 4)
glBindFramebuffer(target = GL_DRAW_FRAMEBUFFER, framebuffer = 5)
glBlitFramebuffer(srcX0 = 0, srcY0 = 0, srcX1 = 100, srcY1 = 50, dstX0 = 0, dstY0 = 0, dstX1 = 100, dstY1 = 50, mask = GL_COLOR_BUFFER_BIT, filter = GL_NEAREST)
glColorMask(red = GL_FALSE, green = GL_FALSE, blue = GL_FALSE, alpha = GL_TRUE)
glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {0, 0, 0, 1})
glColorMask(red = GL_TRUE, green = GL_TRUE, blue = GL_TRUE, alpha = GL_TRUE)
glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 0)
""")
        self.assertEqual(r["renderPassCount"], 1)
        p = r["renderPasses"][0]
        self.assertEqual((p["fbo"], p["draws"], p["clears"]), (5, 0, 1))
        self.assertEqual(att(r, 0, "COLOR0")["firstOp"], "partialclear")
        self.assertEqual((p["load"], p["store"]), (RGBA8, RGBA8))
        # glClear with a partial mask too
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)\n"
                  "glColorMask(red = GL_TRUE, green = GL_TRUE, blue = GL_TRUE, alpha = GL_FALSE)\n"
                  "glClear(mask = GL_COLOR_BUFFER_BIT)\n"
                  "glColorMask(red = GL_TRUE, green = GL_TRUE, blue = GL_TRUE, alpha = GL_TRUE)\n",
                  DRAW_QUAD)
        self.assertEqual(r["totals"]["load"], RGBA8)

    def test_scissored_clear_is_partial(self):
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)\n"
                  "glEnable(cap = GL_SCISSOR_TEST)\n"
                  "glClear(mask = GL_COLOR_BUFFER_BIT)\n"
                  "glDisable(cap = GL_SCISSOR_TEST)\n", DRAW_QUAD)
        self.assertEqual(r["totals"]["load"], RGBA8)

    def test_depth_written_only_with_depth_test_and_mask(self):
        # no depth test: depth is loaded (the draw touches the framebuffer) but not stored
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n"
                  "glClearBufferfv(buffer = GL_COLOR, drawbuffer = 0, value = {1, 1, 1, 1})\n"
                  "glDisable(cap = GL_DEPTH_TEST)\n", DRAW_QUAD)
        self.assertTrue(att(r, 0, "DEPTH")["loaded"])
        self.assertFalse(att(r, 0, "DEPTH")["stored"])
        self.assertEqual(r["totals"]["store"], RGBA8)
        # depth test on, mask off: read, not written
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n"
                  "glEnable(cap = GL_DEPTH_TEST)\n"
                  "glDepthMask(flag = GL_FALSE)\n", DRAW_QUAD)
        self.assertFalse(att(r, 0, "DEPTH")["stored"])
        # a depth clear with the mask off clears nothing
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n"
                  "glDepthMask(flag = GL_FALSE)\n"
                  "glClear(mask = GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT)\n"
                  "glEnable(cap = GL_DEPTH_TEST)\n", DRAW_QUAD)
        self.assertFalse(att(r, 0, "COLOR0")["loaded"])
        self.assertTrue(att(r, 0, "DEPTH")["loaded"])

    def test_colour_mask_off_draw_does_not_store_colour(self):
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 1)\n"
                  "glDepthMask(flag = GL_TRUE)\n"
                  "glClearBufferfv(buffer = GL_DEPTH, drawbuffer = 0, value = &1)\n"
                  "glEnable(cap = GL_DEPTH_TEST)\n"
                  "glColorMask(red = GL_FALSE, green = GL_FALSE, blue = GL_FALSE, alpha = GL_FALSE)\n",
                  DRAW_ATOMS,
                  "glColorMask(red = GL_TRUE, green = GL_TRUE, blue = GL_TRUE, alpha = GL_TRUE)\n")
        self.assertFalse(att(r, 0, "COLOR0")["stored"])
        self.assertEqual(r["totals"]["store"], DEPTH24)

    def test_draw_buffers(self):
        # glDrawBuffers {COLOR0, COLOR1}: both touched; glClearBuffer's drawbuffer index
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 7)\n"
                  "glClearBufferfv(buffer = GL_COLOR, drawbuffer = 1, value = {0, 0, 0, 0})\n",
                  DRAW_QUAD)
        self.assertTrue(att(r, 0, "COLOR0")["loaded"])
        self.assertFalse(att(r, 0, "COLOR1")["loaded"])
        self.assertEqual(r["totals"]["store"], 2 * RGBA8)
        # glDrawBuffers &GL_NONE: a depth-only pass
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 8)\n"
                  "glDepthMask(flag = GL_TRUE)\n"
                  "glClearBufferfv(buffer = GL_DEPTH, drawbuffer = 0, value = &1)\n"
                  "glEnable(cap = GL_DEPTH_TEST)\n", DRAW_ATOMS)
        self.assertEqual([a["attachment"] for a in r["renderPasses"][0]["attachments"]],
                         ["DEPTH"])
        self.assertEqual((r["totals"]["load"], r["totals"]["store"]), (0, DEPTH24))

    def test_pass_enders(self):
        for ender in ("glFinish()", "glFlush()",
                      "glReadPixels(x = 0, y = 0, width = 100, height = 50, format = GL_RGBA, "
                      "type = GL_UNSIGNED_BYTE, pixels = 0x7f3ab6c4e010)",
                      "glCopyTexSubImage2D(target = GL_TEXTURE_2D, level = 0, xoffset = 0, "
                      "yoffset = 0, x = 0, y = 0, width = 4, height = 4)"):
            calls = tt.read_calls(dump(SETUP, "glBindFramebuffer(target = GL_FRAMEBUFFER, "
                                       "framebuffer = 2)\n", DRAW_QUAD, ender + "\n", DRAW_QUAD))
            r = tt.analyse(calls, split="whole")
            if ender.startswith("glReadPixels"):
                self.assertEqual(r["renderPassCount"], 1, ender)  # the frame ends there
            else:
                self.assertEqual(r["renderPassCount"], 2, ender)
                self.assertTrue(r["renderPasses"][1]["attachments"][0]["loaded"])


class Frames(unittest.TestCase):
    def test_last_frame_is_measured_and_setup_costs_nothing(self):
        text = dump(SETUP, UPLOADS, CLEAR_FBO1, DRAW_ATOMS,
                    "glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)\n", DRAW_QUAD,
                    "glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 0)\n",
                    UPLOADS, CLEAR_FBO1, DRAW_ATOMS,
                    "glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 0)\n", READBACK)
        r = tt.analyse(text)
        self.assertEqual(r["frame"]["framesFound"], 2)
        self.assertEqual(r["renderPassCount"], 1)
        self.assertEqual(r["totals"]["bytesPerFrame"], RGBA8 + DEPTH24)
        rp = r["info"]["readPixels"]
        self.assertEqual((len(rp), rp[0]["bytes"]), (1, RGBA8))
        # the same frames told apart by their repetition (no uploads to go by)
        text = dump(SETUP, CLEAR_FBO1, DRAW_ATOMS, CLEAR_FBO1, DRAW_ATOMS, CLEAR_FBO1,
                    DRAW_ATOMS, READBACK)
        r = tt.analyse(text, split="period")
        self.assertEqual(r["frame"]["framesFound"], 3)
        self.assertEqual(r["renderPassCount"], 1)
        r = tt.analyse(text, split="upload", expect_frames=3)
        self.assertEqual((r["frame"]["split"], r["renderPassCount"]), ("period", 1))

    def test_state_carries_over_from_earlier_frames(self):
        # the invalidation of frame 1 makes frame 2's load unnecessary
        r = frame("glBindFramebuffer(target = GL_FRAMEBUFFER, framebuffer = 2)\n", DRAW_QUAD,
                  "glInvalidateFramebuffer(target = GL_FRAMEBUFFER, numAttachments = 1, "
                  "attachments = &GL_COLOR_ATTACHMENT0)\n")
        self.assertEqual((r["totals"]["load"], r["totals"]["store"]), (0, 0))


class RealTrace(unittest.TestCase):
    """apitrace 11.1 `dump` of jcf-render --bundle generated/scientific.bundle on C60 at
    1920x1080, --frames 2 (shader, uniform and vertex-layout calls left out)."""

    def test_scientific(self):
        r = tt.analyse(os.path.join(HERE, "dumps", "scientific_c60_1920x1080_2frames.dump"))
        s = 1920 * 1080
        msaa, single = s * 4 * 4, s * 4
        self.assertEqual(r["frame"]["framesFound"], 2)
        self.assertEqual(r["renderPassCount"], 4)
        self.assertEqual([p["fbo"] for p in r["renderPasses"]], [1, 2, 4, 5])
        t = r["totals"]
        self.assertEqual(t["load"], 2 * msaa + single)       # pass 2 (both), the alpha fix-up
        self.assertEqual(t["store"], 4 * msaa + 2 * single)  # passes 1, 2; fix-up; output
        self.assertEqual(t["resolveRead"], msaa)
        self.assertEqual(t["resolveWrite"], single)
        self.assertEqual(t["textureRead"], single)
        self.assertEqual(t["bytesPerFrame"], 7 * msaa + 5 * single)
        self.assertEqual(r["warnings"], [])


if __name__ == "__main__":
    unittest.main(verbosity=1)
