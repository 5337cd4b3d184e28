#include "glint/gl/gl_renderer.hpp"

#include <stdexcept>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>
#include <fmt/format.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "glint/runtime/uniforms.hpp"

namespace glint::gl {

std::unique_ptr<Context> Context::create(bool es, std::string& error) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) return error = "EGL has no eglGetPlatformDisplayEXT (install libegl-mesa0)", nullptr;
  EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr))
    return error = "no surfaceless EGL display (install libegl-mesa0 libgl1-mesa-dri)", nullptr;
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                   es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1)
    return eglTerminate(dpy), error = "no EGL config for the requested API", nullptr;
  if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) return eglTerminate(dpy), error = "eglBindAPI failed", nullptr;
  const EGLint es_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  const EGLint gl_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, es ? es_attribs : gl_attribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
    return eglTerminate(dpy), error = "cannot create a current GL context", nullptr;
  std::unique_ptr<Context> c(new Context);
  c->display_ = dpy;
  c->context_ = ctx;
  c->es_ = es;
  c->renderer_ = fmt::format("{} / {}", reinterpret_cast<const char*>(glGetString(GL_VERSION)),
                             reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  return c;
}

Context::~Context() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

namespace {

void check_gl(const char* what) {
  if (GLenum e = glGetError(); e != GL_NO_ERROR) throw std::runtime_error(fmt::format("GL error 0x{:x} in {}", e, what));
}

GLuint compile(GLenum stage, const std::string& src) {
  GLuint s = glCreateShader(stage);
  const char* text = src.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(fmt::format("GL shader compile failed: {}", log));
  }
  return s;
}

// Objects of one draw, deleted on scope exit.
struct GlObjects {
  std::vector<GLuint> buffers, textures, renderbuffers, framebuffers, vaos;
  GLuint program = 0;
  ~GlObjects() {
    glDeleteBuffers(GLsizei(buffers.size()), buffers.data());
    glDeleteTextures(GLsizei(textures.size()), textures.data());
    glDeleteRenderbuffers(GLsizei(renderbuffers.size()), renderbuffers.data());
    glDeleteFramebuffers(GLsizei(framebuffers.size()), framebuffers.data());
    glDeleteVertexArrays(GLsizei(vaos.size()), vaos.data());
    if (program) glDeleteProgram(program);
  }
  GLuint buffer() { GLuint b; glGenBuffers(1, &b); buffers.push_back(b); return b; }
  GLuint texture() { GLuint t; glGenTextures(1, &t); textures.push_back(t); return t; }
};

}  // namespace

ImageRGBA render(const Context& ctx, const vk::Draw& d, const std::string& vertex, const std::string& fragment) {
  GlObjects o;
  GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  o.program = glCreateProgram();
  glAttachShader(o.program, vs);
  glAttachShader(o.program, fs);
  glLinkProgram(o.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(o.program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[4096];
    glGetProgramInfoLog(o.program, sizeof log, nullptr, log);
    throw std::runtime_error(fmt::format("GL program link failed: {}", log));
  }
  glUseProgram(o.program);

  // Uniform blocks by name; GL's clip space: y up, depth -1..1.
  glm::mat4 view = glm::lookAtRH(glm::vec3(d.camera.eye), glm::vec3(d.camera.target), glm::vec3(d.camera.up));
  const vk::FrameValues frame = vk::frame_values(
      d, glm::perspectiveRH_NO(float(glm::radians(d.camera.fov_degrees)), float(d.width) / float(d.height), 0.05f, 100.0f) *
             view);
  GLuint binding = 0;
  for (const auto& block : d.reflection["uniform_blocks"]) {
    std::string error;
    auto bytes = d.material_block && block["block"] == "Material" ? *d.material_block
                                                                   : vk::fill_block(block, frame, d.material, error);
    if (!error.empty()) throw std::runtime_error(error);
    GLuint index = glGetUniformBlockIndex(o.program, block["block"].get<std::string>().c_str());
    if (index == GL_INVALID_INDEX) throw std::runtime_error(fmt::format("GL program has no block {}", block["block"].get<std::string>()));
    GLuint buf = o.buffer();
    glBindBuffer(GL_UNIFORM_BUFFER, buf);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(bytes.size()), bytes.data(), GL_STATIC_DRAW);
    glUniformBlockBinding(o.program, index, binding);
    glBindBufferBase(GL_UNIFORM_BUFFER, binding, buf);
    ++binding;
  }
  check_gl("uniform blocks");

  // Textures by sampler name.
  static const char* kTerms[] = {"ambient", "diffuse", "specular", "emissive"};
  GLint unit = 0;
  for (const auto& smp : d.reflection["samplers"]) {
    const std::string name = smp["name"];
    GLint loc = glGetUniformLocation(o.program, name.c_str());
    GLuint tex = o.texture();
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    if (name == "environment" || name == "probe_distance") {
      // The environment's gloss chain, or the probe's inverse-distance cube
      // (depth variants), both seamless cubes bound by sampler name.
      const cube::Chain* chain = name == "environment" ? d.environment : d.probe.inverse_distance;
      if (!chain) throw std::runtime_error(fmt::format("the variant samples {} but none was given", name));
      const cube::Chain& env = *chain;
      glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
      for (int l = 0; l < env.level_count(); ++l)
        for (int f = 0; f < 6; ++f)
          glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), l, GL_RGBA32F, env.levels[size_t(l)].size,
                       env.levels[size_t(l)].size, 0, GL_RGBA, GL_FLOAT, env.levels[size_t(l)].faces[size_t(f)].data());
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, env.level_count() - 1);
      for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, w, GL_CLAMP_TO_EDGE);
      if (!ctx.es()) glEnable(0x884F);  // GL_TEXTURE_CUBE_MAP_SEAMLESS (always on in ES 3)
    } else {
      const ImageRGBA* img = nullptr;
      for (int t = 0; t < 4; ++t)
        if (name == fmt::format("{}_texture", kTerms[t])) img = d.textures[size_t(t)];
      if (!img) throw std::runtime_error(fmt::format("no texture for sampler {}", name));
      glBindTexture(GL_TEXTURE_2D, tex);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, img->width, img->height, 0, GL_RGBA, GL_FLOAT, img->pixels.data());
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }
    glUniform1i(loc, unit++);
  }
  check_gl("textures");

  // Geometry, attributes by name.
  const vk::Mesh& m = *d.mesh;
  GLuint vao;
  glGenVertexArrays(1, &vao);
  o.vaos.push_back(vao);
  glBindVertexArray(vao);
  auto attribute = [&](const char* name, const void* data, size_t bytes, GLint comps) {
    GLint loc = glGetAttribLocation(o.program, name);
    if (loc < 0) return;
    GLuint b = o.buffer();
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(GLuint(loc));
    glVertexAttribPointer(GLuint(loc), comps, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute("in_position", m.positions.data(), m.positions.size() * 12, 3);
  attribute("in_normal", m.normals.data(), m.normals.size() * 12, 3);
  attribute("in_uv", m.uvs.data(), m.uvs.size() * 8, 2);
  GLuint ib = o.buffer();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ib);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
  check_gl("geometry");

  // Float framebuffer.
  GLuint fbo, rb[2];
  glGenFramebuffers(1, &fbo);
  o.framebuffers.push_back(fbo);
  glGenRenderbuffers(2, rb);
  o.renderbuffers.insert(o.renderbuffers.end(), {rb[0], rb[1]});
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, d.width, d.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, d.width, d.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("float framebuffer incomplete (needs EXT_color_buffer_float)");
  glViewport(0, 0, d.width, d.height);
  glClearColor(0, 0, 0, 0);
  glClearDepthf(1.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, GLsizei(m.indices.size()), GL_UNSIGNED_INT, nullptr);
  check_gl("draw");

  ImageRGBA img{d.width, d.height, std::vector<glm::vec4>(size_t(d.width) * size_t(d.height))};
  std::vector<glm::vec4> rows(img.pixels.size());
  glReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_FLOAT, rows.data());
  check_gl("read-back");
  for (int y = 0; y < d.height; ++y)  // GL's row 0 is the bottom
    std::copy_n(rows.begin() + ptrdiff_t(y) * d.width, d.width, img.pixels.begin() + ptrdiff_t(d.height - 1 - y) * d.width);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

}  // namespace glint::gl
