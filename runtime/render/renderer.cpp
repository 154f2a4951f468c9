#include "jcf/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "jcf/gles/program_builder.h"

namespace jcf::render {
namespace {

using bundle::PassKind;
using bundle::TargetFormat;

constexpr const char* kOutput = "output";

GLuint makeTexture(TargetFormat format, int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  bool depth = format == TargetFormat::Depth24;
  GLenum internal = depth ? GL_DEPTH_COMPONENT24 : format == TargetFormat::R8 ? GL_R8 : GL_RGBA8;
  glTexStorage2D(GL_TEXTURE_2D, 1, internal, w, h);
  // Depth textures are not filterable in ES 3.0 except through comparison (shadow maps).
  GLint filter = depth ? GL_NEAREST : GL_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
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

Mat4 shadowBias() {  // clip [-1, 1] -> texture [0, 1], depth pulled towards the light a little
  return {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 0.5f, 0.5f, 0.5f - 0.0015f, 1};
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
  std::unique_ptr<Renderer> r(new Renderer());
  r->bundle_ = bundle;
  r->width_ = width;
  r->height_ = height;
  r->programCache_ = programCache;
  if (!r->build(error)) return nullptr;
  return r;
}

Renderer::~Renderer() {
  for (auto& [name, p] : programs_) glDeleteProgram(p.id);
  for (auto& [name, t] : textures_) glDeleteTextures(1, &t.id);
  glDeleteFramebuffers(static_cast<GLsizei>(framebuffers_.size()), framebuffers_.data());
  GLuint buffers[] = {quadBuffer_, boxBuffer_, boxIndices_, atomInstances_, connectorInstances_};
  glDeleteBuffers(5, buffers);
  GLuint vaos[] = {atomVao_, connectorVao_, emptyVao_};
  glDeleteVertexArrays(3, vaos);
}

bool Renderer::build(std::string& error) {
  for (const auto& p : bundle_.programs) {
    gles::ProgramBuild built = programCache_
                                   ? programCache_->build(p.vertexSource, p.fragmentSource)
                                   : gles::buildProgram(p.vertexSource, p.fragmentSource);
    if (!built.ok) {
      error = "program " + p.name + ": the driver rejected it: " + built.log;
      return false;
    }
    GLuint id = built.program;
    Program& program = programs_[p.name];
    program.id = id;
    program.info = &p;
    glUseProgram(id);
    for (const auto& s : p.samplers) {
      GLint loc = glGetUniformLocation(id, s.name.c_str());
      if (loc >= 0) glUniform1i(loc, static_cast<GLint>(s.unit));
    }
    for (const auto& v : p.values) {
      GLint loc = glGetUniformLocation(id, v.name.c_str());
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
  textures_[kOutput] = {makeTexture(TargetFormat::Rgba8, width_, height_), width_, height_,
                        TargetFormat::Rgba8};
  textures_[std::string(kOutput) + ".depth"] = {makeTexture(TargetFormat::Depth24, width_, height_),
                                                width_, height_, TargetFormat::Depth24};
  for (const auto& t : bundle_.targets) {
    int w = t.fixedSize ? static_cast<int>(t.fixedSize)
                        : std::max(1, width_ / static_cast<int>(t.sizeDivisor));
    int h = t.fixedSize ? static_cast<int>(t.fixedSize)
                        : std::max(1, height_ / static_cast<int>(t.sizeDivisor));
    Texture tex{makeTexture(t.format, w, h), w, h, t.format};
    if (t.name == "noise" && !bundle_.noiseTexture.empty()) {
      // Not rendered: the bundle's random-vector texture, tiled over the screen.
      w = h = static_cast<int>(bundle_.noiseSize);
      glDeleteTextures(1, &tex.id);
      tex = {makeTexture(TargetFormat::Rgba8, w, h), w, h, TargetFormat::Rgba8};
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE,
                      bundle_.noiseTexture.data());
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }
    if (t.format == TargetFormat::Depth24 && t.fixedSize) {
      // Shadow maps are read through sampler2DShadow: compare, with bilinear PCF.
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    textures_[t.name] = tex;
  }
  for (const auto& pass : bundle_.passes) {
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    std::vector<GLenum> drawBuffers;
    for (std::size_t i = 0; i < pass.colorTargets.size(); ++i) {
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i),
                             GL_TEXTURE_2D, textures_.at(pass.colorTargets[i]).id, 0);
      drawBuffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
    }
    if (drawBuffers.empty()) {
      GLenum none = GL_NONE;
      glDrawBuffers(1, &none);
      glReadBuffer(GL_NONE);
    } else {
      glDrawBuffers(static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
    }
    if (!pass.depthTarget.empty()) {
      std::string depth =
          pass.depthTarget == kOutput ? std::string(kOutput) + ".depth" : pass.depthTarget;
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                             textures_.at(depth).id, 0);
    }
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    framebuffers_.push_back(fbo);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      error = "pass " + pass.name + ": framebuffer incomplete (0x" + std::to_string(status) + ")";
      return false;
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  // Geometry shared by every draw of a kind; attribute locations are fixed by the shaders.
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  std::vector<float> box;
  std::vector<std::uint16_t> boxIndices;
  boxGeometry(box, boxIndices);
  GLuint buffers[5];
  glGenBuffers(5, buffers);
  quadBuffer_ = buffers[0];
  boxBuffer_ = buffers[1];
  boxIndices_ = buffers[2];
  atomInstances_ = buffers[3];
  connectorInstances_ = buffers[4];
  GLuint vaos[3];
  glGenVertexArrays(3, vaos);
  atomVao_ = vaos[0];
  connectorVao_ = vaos[1];
  emptyVao_ = vaos[2];

  glBindVertexArray(atomVao_);
  glBindBuffer(GL_ARRAY_BUFFER, quadBuffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, atomInstances_);
  auto atomStride = static_cast<GLsizei>(sizeof(AtomInstance));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, atomStride, nullptr);
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, atomStride,
                        reinterpret_cast<const void*>(offsetof(AtomInstance, color)));
  glVertexAttribDivisor(2, 1);

  glBindVertexArray(connectorVao_);
  glBindBuffer(GL_ARRAY_BUFFER, boxBuffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(box.size() * sizeof(float)), box.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, boxIndices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(boxIndices.size() * 2),
               boxIndices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, connectorInstances_);
  auto bondStride = static_cast<GLsizei>(sizeof(ConnectorInstance));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, bondStride, nullptr);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, bondStride,
                        reinterpret_cast<const void*>(offsetof(ConnectorInstance, bx)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, bondStride,
                        reinterpret_cast<const void*>(offsetof(ConnectorInstance, colorA)));
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, bondStride,
                        reinterpret_cast<const void*>(offsetof(ConnectorInstance, colorB)));
  for (GLuint a = 1; a <= 4; ++a) glVertexAttribDivisor(a, 1);
  glBindVertexArray(0);
  GLenum glError = glGetError();
  if (glError != GL_NO_ERROR) {
    error = "GL error 0x" + std::to_string(glError) + " while building the renderer";
    return false;
  }
  return true;
}

GLint Renderer::location(Program& p, const std::string& name) {
  auto it = p.locations.find(name);
  if (it != p.locations.end()) return it->second;
  GLint loc = glGetUniformLocation(p.id, name.c_str());
  p.locations[name] = loc;
  return loc;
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

void Renderer::setFrameUniforms(Program& p, const bundle::Pass& pass, const FrameCamera& camera,
                                const std::array<Mat4, 4>& lightViews,
                                const std::array<Mat4, 4>& lightProjs) {
  auto mat = [&](const char* name, const Mat4& m) {
    GLint loc = location(p, name);
    if (loc >= 0) glUniformMatrix4fv(loc, 1, GL_FALSE, m.data());
  };
  if (pass.kind == PassKind::Shadow) {
    auto slot = static_cast<std::size_t>(pass.lightSlot);
    mat("uModelView", multiply(lightViews[slot], camera.view));
    mat("uProj", lightProjs[slot]);
  } else {
    mat("uModelView", camera.view);
    mat("uProj", camera.projection);
  }
  GLint loc = location(p, "uFrame");
  if (loc >= 0) glUniform4fv(loc, 1, camera.frame.data());
  if ((loc = location(p, "uNearFar")) >= 0) glUniform2f(loc, camera.nearPlane, camera.farPlane);
  if ((loc = location(p, "uProjScale")) >= 0) glUniform2fv(loc, 1, camera.projScale.data());
  if ((loc = location(p, "uTexelSize")) >= 0 && !pass.colorTargets.empty()) {
    const Texture& t = textures_.at(pass.colorTargets[0]);
    glUniform2f(loc, 1.0f / static_cast<float>(t.width), 1.0f / static_cast<float>(t.height));
  }
  for (const auto& in : pass.inputs)
    if (in.sampler == "uAo" && (loc = location(p, "uAoTexelSize")) >= 0) {
      const Texture& t = textures_.at(in.target);
      glUniform2f(loc, 1.0f / static_cast<float>(t.width), 1.0f / static_cast<float>(t.height));
    }
  for (const auto& light : bundle_.lights) {
    std::string i = std::to_string(light.slot);
    if (light.movable) {
      if ((loc = location(p, "uLight" + i + "Position")) >= 0)
        glUniform3fv(loc, 1, light.position.data());
      if ((loc = location(p, "uLight" + i + "Color")) >= 0)
        glUniform3fv(loc, 1, light.color.data());
    }
    if (light.castsShadow)
      mat(("uShadowMatrix" + i).c_str(),
          multiply(shadowBias(), multiply(lightProjs[light.slot], lightViews[light.slot])));
  }
}

void Renderer::draw(const bundle::Pass& pass, const Scene&) {
  if (pass.kind == PassKind::Fullscreen) {
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  } else if (pass.object == "atom" && atomCount_) {
    glBindVertexArray(atomVao_);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(atomCount_));
  } else if (pass.object == "connector" && connectorCount_) {
    glBindVertexArray(connectorVao_);
    glDrawElementsInstanced(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, nullptr,
                            static_cast<GLsizei>(connectorCount_));
  }
  glBindVertexArray(0);
}

std::string Renderer::render(const Scene& scene, bool timePasses) {
  timings_.clear();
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

  FrameCamera camera = jitterLens(
      frameScene(bundle_.camera, scene, static_cast<float>(width_) / static_cast<float>(height_)),
      bundle_.camera.orthographic, lensJitter_[0], lensJitter_[1], lensJitter_[2]);
  // The lighting provider: each shadow caster's view and projection, in camera view space.
  std::array<Mat4, 4> lightViews{}, lightProjs{};
  const std::array<float, 3> centre{camera.frame[0], camera.frame[1], camera.frame[2]};
  float r = camera.frame[3] * 1.05f;
  for (const auto& light : bundle_.lights) {
    if (!light.castsShadow || light.slot >= 4) continue;
    std::array<float, 3> p = light.position;
    float len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    std::array<float, 3> up = std::abs(p[1]) > 0.99f * len ? std::array<float, 3>{1, 0, 0}
                                                           : std::array<float, 3>{0, 1, 0};
    if (light.kind == bundle::LightKind::Directional) {
      std::array<float, 3> eye{centre[0] + p[0] / len * 2 * r, centre[1] + p[1] / len * 2 * r,
                               centre[2] + p[2] / len * 2 * r};
      lightViews[light.slot] = lookAt(eye, centre, up);
      lightProjs[light.slot] = orthographic(r, r, r, 3 * r);
    } else {
      float distance = len * camera.frame[3];
      std::array<float, 3> eye{centre[0] + p[0] * camera.frame[3],
                               centre[1] + p[1] * camera.frame[3],
                               centre[2] + p[2] * camera.frame[3]};
      lightViews[light.slot] = lookAt(eye, centre, up);
      float tanHalf = std::tan(std::asin(std::min(0.999f, r / distance)));
      lightProjs[light.slot] =
          perspective(tanHalf, 1, std::max(distance - r, 1e-3f * distance), distance + r);
    }
  }

  const auto& bg = bundle_.camera.background;
  for (std::size_t i = 0; i < bundle_.passes.size(); ++i) {
    const bundle::Pass& pass = bundle_.passes[i];
    auto start = std::chrono::steady_clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffers_[i]);
    const Texture& size = pass.colorTargets.empty() ? textures_.at(pass.depthTarget)
                                                    : textures_.at(pass.colorTargets[0]);
    glViewport(0, 0, size.width, size.height);
    if (pass.clearColor) {
      // The colour (attachment 0) gets the display-encoded (gamma 2) background, like the
      // shaders' output; further attachments (the SSAO normal) get 0, whose alpha 0 marks
      // the background for the post passes (shader_src/post/README.md).
      const GLfloat background[4] = {std::sqrt(bg[0]), std::sqrt(bg[1]), std::sqrt(bg[2]), 1};
      const GLfloat zero[4] = {0, 0, 0, 0};
      for (std::size_t a = 0; a < pass.colorTargets.size(); ++a)
        glClearBufferfv(GL_COLOR, static_cast<GLint>(a), a == 0 ? background : zero);
    }
    if (pass.clearDepth) {
      glDepthMask(GL_TRUE);
      const GLfloat far = 1;
      glClearBufferfv(GL_DEPTH, 0, &far);
    }
    // A fullscreen pass writes every pixel of its targets, so it needs no clear.
    if (pass.depthTest)
      glEnable(GL_DEPTH_TEST);
    else
      glDisable(GL_DEPTH_TEST);
    glDepthMask(pass.depthWrite ? GL_TRUE : GL_FALSE);
    if (pass.cull == bundle::CullMode::None) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
      glCullFace(pass.cull == bundle::CullMode::Back ? GL_BACK : GL_FRONT);
    }
    Program& program = programs_.at(pass.program);
    glUseProgram(program.id);
    for (const auto& in : pass.inputs)
      for (const auto& s : program.info->samplers)
        if (s.name == in.sampler) {
          glActiveTexture(GL_TEXTURE0 + s.unit);
          glBindTexture(GL_TEXTURE_2D, textures_.at(in.target).id);
        }
    setFrameUniforms(program, pass, camera, lightViews, lightProjs);
    draw(pass, scene);
    for (const auto& in : pass.inputs)
      for (const auto& s : program.info->samplers)
        if (s.name == in.sampler) {
          glActiveTexture(GL_TEXTURE0 + s.unit);
          glBindTexture(GL_TEXTURE_2D, 0);
        }
    if (timePasses) {
      glFinish();
      double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      timings_.push_back({pass.name, ms});
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  GLenum e = glGetError();
  return e == GL_NO_ERROR ? "" : "GL error 0x" + std::to_string(e) + " while rendering";
}

std::vector<std::uint8_t> Renderer::readOutput() const { return readTarget(kOutput).rgba; }

TargetImage Renderer::readTarget(const std::string& name) const {
  auto it = textures_.find(name);
  if (it == textures_.end() || it->second.format == TargetFormat::Depth24) return {};
  const Texture& t = it->second;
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
