#include "mesa_nir.h"

#include <GLES3/gl3.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace jcf::budget::testing {

MesaContext::MesaContext() {
  setenv("MESA_GLSL", "dump", 1);  // read by Mesa when each context is created
  // A shader-cache hit would skip compilation and print nothing: budget_tests' gles environment
  // disables the cache before it initializes the display (JCF_GLES_ENVIRONMENT_NO_SHADER_CACHE).
  context_ = gles::HeadlessContext::create(error_);
  if (context_) error_.clear();
}

std::string MesaContext::renderer() const {
  const GLubyte* r = glGetString(GL_RENDERER);
  return r != nullptr ? reinterpret_cast<const char*>(r) : "";
}

std::string MesaContext::linkAndCapture(const std::string& vs, const std::string& fs, bool& linked,
                                        std::string& log) {
  char path[] = "/tmp/jcf_mesa_dump_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return {};
  std::fflush(stdout);
  std::fflush(stderr);
  const int savedOut = dup(1), savedErr = dup(2);
  dup2(fd, 1);
  dup2(fd, 2);

  GLuint program = glCreateProgram();
  GLuint shaders[2];
  const std::string* sources[2] = {&vs, &fs};
  const GLenum kinds[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
  for (int i = 0; i < 2; ++i) {
    shaders[i] = glCreateShader(kinds[i]);
    const char* text = sources[i]->c_str();
    glShaderSource(shaders[i], 1, &text, nullptr);
    glCompileShader(shaders[i]);
    glAttachShader(program, shaders[i]);
  }
  glLinkProgram(program);
  GLint status = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &status);
  linked = status == GL_TRUE;
  char buf[4096] = {0};
  glGetProgramInfoLog(program, sizeof buf, nullptr, buf);
  log = buf;
  for (GLuint s : shaders) glDeleteShader(s);
  glDeleteProgram(program);

  std::fflush(stdout);
  std::fflush(stderr);
  dup2(savedOut, 1);
  dup2(savedErr, 2);
  close(savedOut);
  close(savedErr);
  close(fd);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  unlink(path);
  return s.str();
}

NirCounts parseFragmentNir(const std::string& dump) {
  NirCounts c;
  const auto at = dump.rfind("shader: MESA_SHADER_FRAGMENT");
  if (at == std::string::npos) return c;
  c.found = true;
  // Not arithmetic: data movement and constants.
  static const std::set<std::string> kSkip = {"load_const", "undefined", "mov", "vec2",
                                              "vec3",       "vec4",      "phi", "intrinsic"};
  static const std::set<std::string> kTex = {"tex", "txb", "txl", "txd", "txf", "txf_ms", "tg4"};
  std::istringstream lines(dump.substr(at));
  std::string line;
  bool inImpl = false;
  while (std::getline(lines, line)) {
    if (line.rfind("impl ", 0) == 0) inImpl = true;
    if (!inImpl) continue;
    if (line == "}") break;
    // "\tvec4 32 ssa_13 = (float16)tex ..." / "\tvec1 32 ssa_6 = fmul ssa_34, ssa_34"
    std::istringstream w(line);
    std::string vec, bits, dst, eq, op;
    if (!(w >> vec >> bits >> dst >> eq >> op) || eq != "=" || vec.rfind("vec", 0) != 0) continue;
    if (op.front() == '(') op = op.substr(op.find(')') + 1);
    if (op.rfind("deref_", 0) == 0 || kSkip.count(op) != 0) continue;
    const double n = std::atof(vec.c_str() + 3);
    if (kTex.count(op) != 0) {
      c.texture += 1;
      c.ops[op] += 1;
      continue;
    }
    if (op == "txs" || op == "query_levels" || op == "lod") continue;
    c.ops[op] += n;
    c.alu += n;
  }
  return c;
}

}  // namespace jcf::budget::testing
