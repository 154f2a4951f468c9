#include "jcf/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>

#include "jcf/bundle/executable.h"
#include "jcf/bundle/srgb.h"
#include "jcf/bundle/target_size.h"
#include "jcf/bundle/vertex_layout.h"
#include "jcf/gles/gl_error.h"
#include "jcf/gles/program_builder.h"

namespace jcf::render {
namespace {

using bundle::PassKind;
using bundle::TargetFormat;

static_assert(sizeof(AtomInstance) == bundle::kAtomInstanceBytes);
static_assert(offsetof(AtomInstance, color) == 16);
static_assert(sizeof(ConnectorInstance) == bundle::kConnectorInstanceBytes);
static_assert(offsetof(ConnectorInstance, bx) == 16);
static_assert(offsetof(ConnectorInstance, colorA) == 28);
static_assert(offsetof(ConnectorInstance, colorB) == 32);

// Filtering and wrapping come from sampler objects (the bundle's SamplerState), so a texture
// needs only its storage.
GLenum internalFormat(TargetFormat format) {
  return format == TargetFormat::Depth24   ? GL_DEPTH_COMPONENT24
         : format == TargetFormat::Depth16 ? GL_DEPTH_COMPONENT16
         : format == TargetFormat::R8      ? GL_R8
         : format == TargetFormat::Rgba16F ? GL_RGBA16F
         : format == TargetFormat::Srgba8  ? GL_SRGB8_ALPHA8
                                           : GL_RGBA8;
}

GLuint makeTexture(TargetFormat format, int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexStorage2D(GL_TEXTURE_2D, 1, internalFormat(format), w, h);
  return t;
}

// ES 3.0 has no multisampled textures: a multisampled target is a renderbuffer, drawn into and
// then resolved by a blit.
GLuint makeMultisampledRenderbuffer(TargetFormat format, std::uint32_t samples, int w, int h) {
  GLuint r = 0;
  glGenRenderbuffers(1, &r);
  glBindRenderbuffer(GL_RENDERBUFFER, r);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, static_cast<GLsizei>(samples),
                                   internalFormat(format), w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return r;
}

// Unit box as 12 triangles wound counter-clockwise seen from outside (for back-face culling).
void boxGeometry(std::vector<float>& corners, std::vector<std::uint16_t>& indices) {
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if (sign < 0) std::swap(u, v);
      auto base = static_cast<std::uint16_t>(corners.size() / 3);
      const float uv[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : uv) {
        float p[3];
        p[axis] = static_cast<float>(sign);
        p[u] = c[0];
        p[v] = c[1];
        corners.insert(corners.end(), p, p + 3);
      }
      for (int k : {0, 1, 2, 0, 2, 3}) indices.push_back(static_cast<std::uint16_t>(base + k));
    }
}

void setValues(GLuint program, const bundle::Program& p) {
  for (const auto& v : p.values) {
    GLint loc = glGetUniformLocation(program, v.name.c_str());
    auto n = static_cast<GLsizei>(v.arraySize);
    switch (v.type) {
      case bundle::ValueType::Float:
        glUniform1fv(loc, n, v.data.data());
        break;
      case bundle::ValueType::Vec2:
        glUniform2fv(loc, n, v.data.data());
        break;
      case bundle::ValueType::Vec3:
        glUniform3fv(loc, n, v.data.data());
        break;
      case bundle::ValueType::Vec4:
        glUniform4fv(loc, n, v.data.data());
        break;
      case bundle::ValueType::Int:
        glUniform1i(loc, static_cast<GLint>(v.data.at(0)));
        break;
      case bundle::ValueType::Mat4:
        glUniformMatrix4fv(loc, n, GL_FALSE, v.data.data());
        break;
    }
  }
}

// Points the VAO's attributes at the instance buffer as vertex_layout.h describes them.
void bindLayout(bundle::DrawObject object, GLuint geometry, GLuint instances, GLsizei stride) {
  for (const bundle::VertexAttribute& a : bundle::vertexLayout(object)) {
    glBindBuffer(GL_ARRAY_BUFFER, a.perInstance ? instances : geometry);
    glEnableVertexAttribArray(a.location);
    GLenum type = a.source == bundle::AttributeSource::Float ? GL_FLOAT : GL_UNSIGNED_BYTE;
    GLboolean normalized = a.source == bundle::AttributeSource::NormalizedU8 ? GL_TRUE : GL_FALSE;
    glVertexAttribPointer(a.location, static_cast<GLint>(a.components), type, normalized,
                          a.perInstance ? stride : 0,
                          reinterpret_cast<const void*>(static_cast<std::uintptr_t>(a.offset)));
    glVertexAttribDivisor(a.location, a.perInstance ? 1 : 0);
  }
}

// The output size is within 1..16384 (Renderer::create), so every extent fits an int.
std::array<int, 2> targetSize(const bundle::Target& t, int width, int height) {
  const auto [w, h] = bundle::targetExtent(t, static_cast<std::uint32_t>(width),
                                           static_cast<std::uint32_t>(height));
  return {static_cast<int>(w), static_cast<int>(h)};
}

// Before anything is allocated: every target within the device's texture size, all of them
// within kMaxTargetBytes.
std::string checkTargetMemory(const bundle::Bundle& b, int width, int height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  std::uint64_t total = 0;
  for (const auto& t : b.targets) {
    auto [w, h] = targetSize(t, width, height);
    if (maxSize > 0 && (w > maxSize || h > maxSize))
      return "target '" + t.name + "' would be " + std::to_string(w) + "x" + std::to_string(h) +
             ", more than this device's GL_MAX_TEXTURE_SIZE " + std::to_string(maxSize) +
             ": render at a smaller size";
    total += bundle::targetBytes(t, static_cast<std::uint32_t>(width),
                                 static_cast<std::uint32_t>(height));
  }
  if (total > Renderer::kMaxTargetBytes)
    return "the bundle's targets need " + std::to_string(total >> 20) + " MiB at " +
           std::to_string(width) + "x" + std::to_string(height) + ", more than the renderer's " +
           std::to_string(Renderer::kMaxTargetBytes >> 20) + " MiB: render at a smaller size";
  return {};
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const bundle::Bundle& bundle, int width, int height,
                                           std::string& error,
                                           gles::ProgramBinaryCache* programCache) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    error = "output size " + std::to_string(width) + "x" + std::to_string(height) +
            " is outside 1..16384";
    return nullptr;
  }
  // What the compiler proved before writing, checked again: a bundle from elsewhere (or
  // damaged in memory) that could not run is refused here, never drawn wrongly.
  if (std::string problem = bundle::checkExecutable(bundle); !problem.empty()) {
    error = "the bundle would not run: " + problem;
    return nullptr;
  }
  if (std::string problem = checkTargetMemory(bundle, width, height); !problem.empty()) {
    error = problem;
    return nullptr;
  }
  std::unique_ptr<Renderer> r(new Renderer());
  r->bundle_ = bundle;
  r->width_ = width;
  r->height_ = height;
  r->programCache_ = programCache;
  if (!r->build(error)) return nullptr;
  return r;
}

Renderer::~Renderer() {
  for (auto& p : programs_) glDeleteProgram(p.id);
  for (auto& t : textures_) {
    if (t.multisampled)
      glDeleteRenderbuffers(1, &t.id);
    else
      glDeleteTextures(1, &t.id);
  }
  for (auto& pairs : resolveFramebuffers_)
    for (auto& pair : pairs) glDeleteFramebuffers(2, pair.data());
  for (auto& [state, s] : samplers_) glDeleteSamplers(1, &s);
  glDeleteFramebuffers(static_cast<GLsizei>(framebuffers_.size()), framebuffers_.data());
  glDeleteBuffers(static_cast<GLsizei>(buffers_.size()), buffers_.data());
  for (auto& [object, vao] : vaos_) glDeleteVertexArrays(1, &vao);
}

bool Renderer::build(std::string& error) {
  if (!buildPrograms(error)) return false;
  buildTargets();
  if (outputTarget_ == bundle::kNoIndex) {
    error = "the bundle has no output target";
    return false;
  }
  for (const auto& pass : bundle_.passes)
    for (const auto& in : pass.inputs) samplerFor(in.state);
  if (!buildFramebuffers(error)) return false;
  buildGeometry();
  if (std::string e = gles::checkGlError("building the renderer"); !e.empty()) {
    error = e;
    return false;
  }
  return true;
}

bool Renderer::buildPrograms(std::string& error) {
  for (const auto& p : bundle_.programs) {
    gles::ProgramBuild built = programCache_
                                   ? programCache_->build(p.vertexSource, p.fragmentSource)
                                   : gles::buildProgram(p.vertexSource, p.fragmentSource);
    if (!built.ok) {
      error = "program " + p.name + ": the driver rejected it: " + built.log;
      return false;
    }
    Program& program = programs_.emplace_back();
    program.id = built.program;
    program.info = &p;
    glUseProgram(program.id);
    for (const auto& s : p.samplers) {
      GLint loc = glGetUniformLocation(program.id, s.name.c_str());
      if (loc >= 0) glUniform1i(loc, static_cast<GLint>(s.unit));
    }
    setValues(program.id, p);
    for (const auto& u : p.uniforms)
      program.uniformLocations.push_back(glGetUniformLocation(program.id, u.name.c_str()));
  }
  return true;
}

void Renderer::buildTargets() {
  for (std::size_t i = 0; i < bundle_.targets.size(); ++i) {
    const bundle::Target& t = bundle_.targets[i];
    auto [w, h] = targetSize(t, width_, height_);
    const bool multisampled = t.samples > 1;
    Texture tex{multisampled ? makeMultisampledRenderbuffer(t.format, t.samples, w, h)
                             : makeTexture(t.format, w, h),
                w, h, t.format, multisampled};
    if (t.role == bundle::TargetRole::NoiseData && !bundle_.noiseTexture.empty())
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE,
                      bundle_.noiseTexture.data());
    if (t.role == bundle::TargetRole::Output) outputTarget_ = static_cast<std::uint32_t>(i);
    textures_.push_back(tex);
    targetSizes_.push_back({w, h});
  }
  // Nothing stays bound from allocating: a pass has exactly its inputs bound (a tiler, and a
  // trace, counts every texture bound at a draw as read).
  glBindTexture(GL_TEXTURE_2D, 0);
}

GLuint Renderer::samplerFor(const bundle::SamplerState& state) {
  std::array<std::uint32_t, 3> key{static_cast<std::uint32_t>(state.filter),
                                   static_cast<std::uint32_t>(state.wrap),
                                   static_cast<std::uint32_t>(state.compare)};
  auto it = samplers_.find(key);
  if (it != samplers_.end()) return it->second;
  GLuint s = 0;
  glGenSamplers(1, &s);
  GLint filter = state.filter == bundle::Filter::Linear ? GL_LINEAR : GL_NEAREST;
  GLint wrap = state.wrap == bundle::Wrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, filter);
  glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, filter);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_S, wrap);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_T, wrap);
  if (state.compare == bundle::DepthCompare::LessOrEqual) {
    glSamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  }
  samplers_[key] = s;
  return s;
}

void Renderer::attach(GLenum framebuffer, GLenum attachment, std::uint32_t target) const {
  const Texture& t = textures_.at(target);
  if (t.multisampled)
    glFramebufferRenderbuffer(framebuffer, attachment, GL_RENDERBUFFER, t.id);
  else
    glFramebufferTexture2D(framebuffer, attachment, GL_TEXTURE_2D, t.id, 0);
}

// One framebuffer per side of each resolve: the blit reads the source's and draws the
// destination's only attachment.
void Renderer::buildResolveFramebuffers(const bundle::Pass& pass) {
  auto& pairs = resolveFramebuffers_.emplace_back();
  for (const auto& r : pass.resolves) {
    std::array<GLuint, 2> fbo{};
    glGenFramebuffers(2, fbo.data());
    const bool depth = bundle::isDepth(textures_.at(r.source).format);
    const GLenum attachment = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    attach(GL_READ_FRAMEBUFFER, attachment, r.source);
    glReadBuffer(depth ? GL_NONE : GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    attach(GL_DRAW_FRAMEBUFFER, attachment, r.destination);
    const GLenum drawBuffer = depth ? GL_NONE : GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &drawBuffer);
    pairs.push_back(fbo);
  }
}

// One framebuffer per render pass, with its first pass's attachments (checkExecutable proved
// every pass of it has the same); a resolve render pass gets a framebuffer pair per resolve.
bool Renderer::buildFramebuffers(std::string& error) {
  for (const auto& pass : bundle_.passes) {
    if (pass.kind == bundle::PassKind::Resolve)
      buildResolveFramebuffers(pass);
    else
      resolveFramebuffers_.emplace_back();
  }
  for (const auto& group : bundle_.renderPasses) {
    const bundle::Pass& pass = bundle_.passes[group.firstPass];
    framebuffers_.push_back(pass.kind == bundle::PassKind::Resolve ? 0
                                                                   : buildPassFramebuffer(pass));
    if (framebuffers_.back() != 0 && !framebufferComplete(framebuffers_.back(), pass.name, error))
      return false;
  }
  for (std::size_t i = 0; i < bundle_.passes.size(); ++i)
    for (std::size_t k = 0; k < resolveFramebuffers_[i].size(); ++k)
      for (GLuint fbo : resolveFramebuffers_[i][k])
        if (!framebufferComplete(fbo, bundle_.passes[i].name + ": resolve " + std::to_string(k),
                                 error))
          return false;
  return true;
}

GLuint Renderer::buildPassFramebuffer(const bundle::Pass& pass) const {
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  std::vector<GLenum> drawBuffers;
  for (std::size_t i = 0; i < pass.colorTargets.size(); ++i) {
    attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i),
           pass.colorTargets[i].target);
    drawBuffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
  }
  if (drawBuffers.empty()) {
    GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glReadBuffer(GL_NONE);
  } else {
    glDrawBuffers(static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
  }
  if (pass.depthTarget != bundle::kNoIndex)
    attach(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, pass.depthTarget);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return fbo;
}

bool Renderer::framebufferComplete(GLuint fbo, const std::string& what, std::string& error) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status == GL_FRAMEBUFFER_COMPLETE) return true;
  error = "pass " + what + ": framebuffer incomplete (" + gles::framebufferStatusName(status) + ")";
  return false;
}

// Each resolve averages the source's samples into the destination (depth: one of them,
// ES 3.0 leaves which to the driver). A source the render pass invalidates is discarded right
// after its blit.
void Renderer::resolve(std::size_t passIndex, const std::vector<std::uint32_t>& invalidate) {
  const bundle::Pass& pass = bundle_.passes[passIndex];
  for (std::size_t k = 0; k < pass.resolves.size(); ++k) {
    const bundle::Resolve& r = pass.resolves[k];
    const auto [w, h] = targetSizes_.at(r.destination);
    const bool depth = bundle::isDepth(textures_.at(r.source).format);
    const auto& fbo = resolveFramebuffers_[passIndex][k];
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, depth ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    if (std::find(invalidate.begin(), invalidate.end(), r.source) != invalidate.end()) {
      const GLenum attachment = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
      glInvalidateFramebuffer(GL_READ_FRAMEBUFFER, 1, &attachment);
    }
  }
}

// At the end of a render pass: the attachments no later pass needs are discarded, so a
// tile-based GPU never writes them back.
void Renderer::invalidateAttachments(const bundle::RenderPass& group) const {
  if (group.invalidate.empty()) return;
  const bundle::Pass& pass = bundle_.passes[group.firstPass];
  std::vector<GLenum> attachments;
  for (std::uint32_t t : group.invalidate) {
    if (t == pass.depthTarget) attachments.push_back(GL_DEPTH_ATTACHMENT);
    for (std::size_t a = 0; a < pass.colorTargets.size(); ++a)
      if (const std::uint32_t attached = pass.colorTargets[a].target; attached == t)
        attachments.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(a));
  }
  glInvalidateFramebuffer(GL_FRAMEBUFFER, static_cast<GLsizei>(attachments.size()),
                          attachments.data());
}

// Geometry shared by every draw of an object; the layout is vertex_layout.h's.
void Renderer::buildGeometry() {
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  std::vector<float> box;
  std::vector<std::uint16_t> boxIndices;
  boxGeometry(box, boxIndices);
  buffers_.resize(5);
  glGenBuffers(5, buffers_.data());
  const GLuint quadBuffer = buffers_[0], boxBuffer = buffers_[1], boxIndexBuffer = buffers_[2];
  atomInstances_ = buffers_[3];
  connectorInstances_ = buffers_[4];
  glBindBuffer(GL_ARRAY_BUFFER, quadBuffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, boxBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(box.size() * sizeof(float)), box.data(),
               GL_STATIC_DRAW);
  for (auto object : {bundle::DrawObject::FullscreenTriangle, bundle::DrawObject::Atoms,
                      bundle::DrawObject::Connectors, bundle::DrawObject::DrawnBounds,
                      bundle::DrawObject::ConnectorQuads}) {
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    vaos_[object] = vao;
  }
  glBindVertexArray(vaos_[bundle::DrawObject::Atoms]);
  bindLayout(bundle::DrawObject::Atoms, quadBuffer, atomInstances_,
             static_cast<GLsizei>(sizeof(AtomInstance)));
  glBindVertexArray(vaos_[bundle::DrawObject::ConnectorQuads]);
  bindLayout(bundle::DrawObject::ConnectorQuads, quadBuffer, connectorInstances_,
             static_cast<GLsizei>(sizeof(ConnectorInstance)));
  glBindVertexArray(vaos_[bundle::DrawObject::Connectors]);
  bindLayout(bundle::DrawObject::Connectors, boxBuffer, connectorInstances_,
             static_cast<GLsizei>(sizeof(ConnectorInstance)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, boxIndexBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(boxIndices.size() * 2),
               boxIndices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

bool Renderer::setLight(std::uint32_t slot, const std::array<float, 3>& position,
                        const std::array<float, 3>& linearColor) {
  for (auto& l : bundle_.lights)
    if (l.slot == slot && l.movable) {
      l.position = position;
      l.color = linearColor;
      return true;
    }
  return false;
}

void Renderer::setFrameUniforms(const Program& p, const bundle::Pass& pass,
                                const FrameValues& frame) {
  for (std::size_t i = 0; i < p.info->uniforms.size(); ++i) {
    GLint loc = p.uniformLocations[i];
    if (loc < 0) continue;
    const UniformValue v = uniformValue(p.info->uniforms[i], pass, frame);
    switch (v.size) {
      case 2:
        glUniform2fv(loc, 1, v.floats.data());
        break;
      case 3:
        glUniform3fv(loc, 1, v.floats.data());
        break;
      case 4:
        glUniform4fv(loc, 1, v.floats.data());
        break;
      case 16:
        glUniformMatrix4fv(loc, 1, GL_FALSE, v.floats.data());
        break;
      default:
        break;
    }
  }
}

void Renderer::draw(const bundle::Pass& pass) {
  glBindVertexArray(vaos_.at(pass.object));
  switch (pass.object) {
    case bundle::DrawObject::FullscreenTriangle:
      glDrawArrays(GL_TRIANGLES, 0, 3);
      break;
    case bundle::DrawObject::DrawnBounds:
      glDrawArrays(GL_TRIANGLES, 0, bundle::kDrawnBoundsVertices);
      break;
    case bundle::DrawObject::Atoms:
      if (atomCount_)
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(atomCount_));
      break;
    case bundle::DrawObject::ConnectorQuads:
      if (connectorCount_)
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(connectorCount_));
      break;
    case bundle::DrawObject::Connectors:
      if (connectorCount_)
        glDrawElementsInstanced(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, nullptr,
                                static_cast<GLsizei>(connectorCount_));
      break;
  }
  glBindVertexArray(0);
}

void Renderer::clearAttachments(const bundle::Pass& pass) {
  const auto& bg = bundle_.camera.background;
  // An RGBA8 target stores display values, so it clears to the encoded background; an sRGB
  // target encodes what it is given (ES 3.0 clears convert like writes), so it gets it linear.
  const GLfloat encoded[4] = {bundle::linearToSrgb(bg[0]), bundle::linearToSrgb(bg[1]),
                              bundle::linearToSrgb(bg[2]), 1};
  const GLfloat linear[4] = {bg[0], bg[1], bg[2], 1};
  const GLfloat transparent[4] = {0, 0, 0, 0};
  for (std::size_t a = 0; a < pass.colorTargets.size(); ++a) {
    const bundle::ColorAttachment& target = pass.colorTargets[a];
    if (target.clear == bundle::ColorClear::Keep) continue;
    const bool srgb = bundle_.targets[target.target].format == TargetFormat::Srgba8;
    const GLfloat* background = srgb ? linear : encoded;
    glClearBufferfv(GL_COLOR, static_cast<GLint>(a),
                    target.clear == bundle::ColorClear::Background ? background : transparent);
  }
  if (pass.clearDepth) {
    glDepthMask(GL_TRUE);
    const GLfloat far = 1;
    glClearBufferfv(GL_DEPTH, 0, &far);
  }
}

void Renderer::setPassState(const bundle::Pass& pass) {
  if (pass.depthTest)
    glEnable(GL_DEPTH_TEST);
  else
    glDisable(GL_DEPTH_TEST);
  glDepthMask(pass.depthWrite ? GL_TRUE : GL_FALSE);
  if (pass.alphaToCoverage)
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  else
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  if (pass.cull == bundle::CullMode::None) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(pass.cull == bundle::CullMode::Back ? GL_BACK : GL_FRONT);
  }
}

void Renderer::bindInputs(const bundle::Pass& pass, const Program& program, bool bind) {
  for (const auto& in : pass.inputs) {
    GLuint unit = program.info->samplers.at(in.sampler).unit;
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, bind ? textures_.at(in.target).id : 0);
    glBindSampler(unit, bind ? samplerFor(in.state) : 0);
  }
}

void Renderer::finishTiming(const bundle::Pass& pass, std::chrono::steady_clock::time_point start,
                            bool timePasses) {
  if (!timePasses) return;
  glFinish();
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  timings_.push_back({pass.name, ms});
}

std::string Renderer::render(const Scene& scene, bool timePasses) {
  timings_.clear();
  // Earlier frames may still be queued (the driver runs behind the calls): without waiting for
  // them the first timed pass would absorb their work.
  if (timePasses) glFinish();
  atomCount_ = scene.atoms.size();
  connectorCount_ = scene.connectors.size();
  glBindBuffer(GL_ARRAY_BUFFER, atomInstances_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(atomCount_ * sizeof(AtomInstance)),
               scene.atoms.data(), GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, connectorInstances_);
  glBufferData(GL_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(connectorCount_ * sizeof(ConnectorInstance)),
               scene.connectors.data(), GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  FrameCamera camera =
      jitterLens(frameScene(zoomed(bundle_.camera, zoom_), scene,
                            static_cast<float>(width_) / static_cast<float>(height_)),
                 bundle_.camera.orthographic, lensJitter_[0], lensJitter_[1], lensJitter_[2]);
  const auto lightViews = shadowLightViews(bundle_.lights, camera);
  const FrameValues frame{camera, lightViews, bundle_.lights, targetSizes_};

  for (std::size_t r = 0; r < bundle_.renderPasses.size(); ++r) runRenderPass(r, frame, timePasses);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // An app may draw its own GL after the frame: leave no pass's coverage state behind.
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  return gles::checkGlError("rendering");
}

// One framebuffer bind for all passes of the render pass; only the first clears.
void Renderer::runRenderPass(std::size_t index, const FrameValues& frame, bool timePasses) {
  const bundle::RenderPass& group = bundle_.renderPasses[index];
  const bundle::Pass& first = bundle_.passes[group.firstPass];
  if (first.kind == bundle::PassKind::Resolve) {
    auto start = std::chrono::steady_clock::now();
    resolve(group.firstPass, group.invalidate);
    finishTiming(first, start, timePasses);
    return;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffers_[index]);
  std::uint32_t sized =
      first.colorTargets.empty() ? first.depthTarget : first.colorTargets.front().target;
  glViewport(0, 0, targetSizes_.at(sized)[0], targetSizes_.at(sized)[1]);
  for (std::uint32_t i = group.firstPass; i < group.firstPass + group.passCount; ++i) {
    const bundle::Pass& pass = bundle_.passes[i];
    auto start = std::chrono::steady_clock::now();
    clearAttachments(pass);
    setPassState(pass);
    const Program& program = programs_.at(pass.program);
    glUseProgram(program.id);
    bindInputs(pass, program, true);
    setFrameUniforms(program, pass, frame);
    draw(pass);
    bindInputs(pass, program, false);
    finishTiming(pass, start, timePasses);
  }
  invalidateAttachments(group);
}

std::vector<std::uint8_t> Renderer::readOutput() const { return readTarget(outputTarget_).rgba; }

TargetImage Renderer::readTarget(std::uint32_t target) const {
  if (target >= textures_.size() || bundle::isDepth(textures_[target].format) ||
      textures_[target].multisampled)
    return {};
  const Texture& t = textures_[target];
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.id, 0);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(t.width) * t.height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // RGBA / UNSIGNED_BYTE is the read format ES 3.0 guarantees for normalized colour buffers.
  glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  // GL's first row is the bottom one; images start at the top.
  TargetImage image{t.width, t.height, std::vector<std::uint8_t>(pixels.size())};
  std::size_t row = static_cast<std::size_t>(t.width) * 4;
  for (int y = 0; y < t.height; ++y)
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                image.rgba.begin() + static_cast<std::ptrdiff_t>((t.height - 1 - y) * row));
  return image;
}

void Renderer::setLensJitter(float dx, float dy, float focusDistance) {
  lensJitter_ = {dx, dy, focusDistance};
}

std::string reloadBundle(std::unique_ptr<Renderer>& current, const bundle::Bundle& next) {
  if (!current) return "reloadBundle: no current renderer";
  std::string error;
  std::unique_ptr<Renderer> replacement =
      Renderer::create(next, current->width(), current->height(), error, current->programCache());
  if (!replacement) return "the new bundle was rejected, the previous one stays: " + error;
  current = std::move(replacement);
  return "";
}

}  // namespace jcf::render
