// OpenGL 4.5 draw path for cavern draw lists: shader, mesh buffers, render targets, read-back.
#include "GlSceneRenderer.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace cavern::bench {

namespace {

const char* VERTEX_SHADER = R"(#version 450 core
layout(location = 0) in vec3 aPosition;   // model frame, metres
layout(location = 1) in vec3 aNormal;     // model frame, unit
uniform mat4 uClipFromModel;              // composed in double by cavern, rounded once
uniform mat4 uEyeFromModel;
uniform mat3 uEyeNormalFromModel;
out vec3 vEyePosition;
out vec3 vEyeNormal;
void main() {
  vec4 p = vec4(aPosition, 1.0);
  vEyePosition = (uEyeFromModel * p).xyz;
  vEyeNormal = uEyeNormalFromModel * aNormal;
  gl_Position = uClipFromModel * p;
}
)";

// engine/raster/Shade.cpp's formula: ambient + per light (base * N.L + specular * max(N.H, 0)^s)
// * radiance, the point light with inverse-square falloff; the normal flipped on back faces.
const char* FRAGMENT_SHADER = R"(#version 450 core
in vec3 vEyePosition;
in vec3 vEyeNormal;
uniform vec4 uBaseColour;   // linear
uniform float uSpecular;
uniform float uShininess;
uniform bool uUnlit;
uniform vec3 uAmbient;
uniform bool uHasDirectional;
uniform vec3 uDirectionalTowards;  // eye frame, unit
uniform vec3 uDirectionalColour;
uniform bool uHasPoint;
uniform vec3 uPointPosition;       // eye frame, metres
uniform vec3 uPointColour;
layout(location = 0) out vec4 oColour;

void addLight(vec3 n, vec3 v, vec3 l, vec3 radiance, vec3 base, inout vec3 rgb) {
  float nDotL = dot(n, l);
  if (!(nDotL > 0.0)) return;
  float spec = 0.0;
  if (uSpecular != 0.0) {
    vec3 h = l + v;
    float hLen = length(h);
    if (hLen > 0.0) spec = uSpecular * pow(max(dot(n, h) / hLen, 0.0), uShininess);
  }
  rgb += radiance * (base * nDotL + vec3(spec));
}

void main() {
  vec4 base = uBaseColour;
  vec3 rgb = base.rgb;
  if (!uUnlit) {
    vec3 p = vEyePosition;
    float pLen = length(p);
    vec3 v = pLen > 0.0 ? -p / pLen : vec3(0.0, 0.0, 1.0);
    vec3 n = vEyeNormal;
    float nLen = length(n);
    n = nLen > 0.0 ? n * ((gl_FrontFacing ? 1.0 : -1.0) / nLen) : v;
    rgb = base.rgb * uAmbient;
    if (uHasDirectional) addLight(n, v, uDirectionalTowards, uDirectionalColour, base.rgb, rgb);
    if (uHasPoint) {
      vec3 toLight = uPointPosition - p;
      float d2 = dot(toLight, toLight);
      if (d2 > 0.0) addLight(n, v, toLight * inversesqrt(d2), uPointColour / d2, base.rgb, rgb);
    }
  }
  oColour = vec4(rgb, base.a);  // linear: the SRGB8_ALPHA8 target encodes (GL_FRAMEBUFFER_SRGB)
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GL shader does not compile: ") + log);
  }
  return s;
}

bool nonZero(const Vec3f& c) { return c.x != 0.0f || c.y != 0.0f || c.z != 0.0f; }

void checkGl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "GL error 0x%04x in %s", static_cast<unsigned>(e), where);
    throw std::runtime_error(buf);
  }
}

}  // namespace

struct GlSceneRenderer::State {
  struct Mesh {
    GLuint vao = 0, positions = 0, normals = 0, indices = 0;
  };
  struct Target {
    GLuint fbo = 0, colour = 0, depth = 0;
    int width = 0, height = 0;
  };
  GLuint program = 0;
  GLint clipFromModel = -1, eyeFromModel = -1, eyeNormalFromModel = -1, baseColour = -1, specular = -1,
        shininess = -1, unlit = -1, ambient = -1, hasDirectional = -1, directionalTowards = -1,
        directionalColour = -1, hasPoint = -1, pointPosition = -1, pointColour = -1;
  // A mesh is its arrays and counts (two draws of one positions array with different index
  // ranges, e.g. clusters, are two meshes).
  struct Key {
    const float* positions;
    const uint32_t* indices;
    uint32_t vertexCount, triangleCount;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    size_t operator()(const Key& k) const noexcept {
      return std::hash<const void*>()(k.positions) ^ (std::hash<const void*>()(k.indices) * 31u) ^
             (size_t(k.vertexCount) << 20) ^ size_t(k.triangleCount);
    }
  };
  std::unordered_map<Key, Mesh, KeyHash> meshes;
  std::vector<Target> targets;
  std::vector<uint32_t> rowColour;
  std::vector<float> rowDepth;

  const Mesh& mesh(const raster::DrawItem& d) {
    const Key key{d.positions, d.indices, d.vertexCount, d.triangleCount};
    auto it = meshes.find(key);
    if (it != meshes.end()) return it->second;
    Mesh m;
    glCreateVertexArrays(1, &m.vao);
    glCreateBuffers(1, &m.positions);
    glNamedBufferStorage(m.positions, GLsizeiptr(d.vertexCount) * 3 * sizeof(float), d.positions, 0);
    glVertexArrayVertexBuffer(m.vao, 0, m.positions, 0, 3 * sizeof(float));
    glVertexArrayAttribFormat(m.vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(m.vao, 0, 0);
    glEnableVertexArrayAttrib(m.vao, 0);
    if (d.normals) {
      glCreateBuffers(1, &m.normals);
      glNamedBufferStorage(m.normals, GLsizeiptr(d.vertexCount) * 3 * sizeof(float), d.normals, 0);
      glVertexArrayVertexBuffer(m.vao, 1, m.normals, 0, 3 * sizeof(float));
      glVertexArrayAttribFormat(m.vao, 1, 3, GL_FLOAT, GL_FALSE, 0);
      glVertexArrayAttribBinding(m.vao, 1, 1);
      glEnableVertexArrayAttrib(m.vao, 1);
    }  // else attribute 1 reads the constant (0, 0, 0, 1): the shader falls back to facing the eye
    glCreateBuffers(1, &m.indices);
    glNamedBufferStorage(m.indices, GLsizeiptr(d.triangleCount) * 3 * sizeof(uint32_t), d.indices, 0);
    glVertexArrayElementBuffer(m.vao, m.indices);
    checkGl("mesh upload");
    return meshes.emplace(key, m).first->second;
  }
};

GlSceneRenderer::GlSceneRenderer() : mState(std::make_unique<State>()) {
  State& s = *mState;
  const GLuint vs = compile(GL_VERTEX_SHADER, VERTEX_SHADER);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, FRAGMENT_SHADER);
  s.program = glCreateProgram();
  glAttachShader(s.program, vs);
  glAttachShader(s.program, fs);
  glLinkProgram(s.program);
  GLint ok = 0;
  glGetProgramiv(s.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(s.program, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GL program does not link: ") + log);
  }
  glDeleteShader(vs);
  glDeleteShader(fs);
  auto at = [&](const char* name) { return glGetUniformLocation(s.program, name); };
  s.clipFromModel = at("uClipFromModel");
  s.eyeFromModel = at("uEyeFromModel");
  s.eyeNormalFromModel = at("uEyeNormalFromModel");
  s.baseColour = at("uBaseColour");
  s.specular = at("uSpecular");
  s.shininess = at("uShininess");
  s.unlit = at("uUnlit");
  s.ambient = at("uAmbient");
  s.hasDirectional = at("uHasDirectional");
  s.directionalTowards = at("uDirectionalTowards");
  s.directionalColour = at("uDirectionalColour");
  s.hasPoint = at("uHasPoint");
  s.pointPosition = at("uPointPosition");
  s.pointColour = at("uPointColour");
  glUseProgram(s.program);

  // cavern's conventions: clip z/w in [0, 1] (reversed: 1 at the near plane, 0 at infinity),
  // window origin bottom-left (rows are flipped at read-back), depth cleared to 0, GREATER.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glDepthRangef(0.0f, 1.0f);
  glClearDepthf(0.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glCullFace(GL_BACK);
  glDisable(GL_DITHER);
  // Linear shader output and clear colour, encoded to sRGB by the target as cavern's output is
  // (llvmpipe's own conversion in its blend stage, as a GL application would have it).
  glEnable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_BLEND);
  checkGl("state set-up");
}

GlSceneRenderer::~GlSceneRenderer() {
  State& s = *mState;
  releaseMeshes();
  for (auto& t : s.targets) {
    glDeleteFramebuffers(1, &t.fbo);
    glDeleteRenderbuffers(1, &t.colour);
    glDeleteRenderbuffers(1, &t.depth);
  }
  glDeleteProgram(s.program);
}

int GlSceneRenderer::addTarget(int width, int height) {
  State::Target t;
  t.width = width;
  t.height = height;
  glCreateRenderbuffers(1, &t.colour);
  glNamedRenderbufferStorage(t.colour, GL_SRGB8_ALPHA8, width, height);
  glCreateRenderbuffers(1, &t.depth);
  glNamedRenderbufferStorage(t.depth, GL_DEPTH_COMPONENT32F, width, height);
  glCreateFramebuffers(1, &t.fbo);
  glNamedFramebufferRenderbuffer(t.fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour);
  glNamedFramebufferRenderbuffer(t.fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  if (glCheckNamedFramebufferStatus(t.fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("GL framebuffer (SRGB8_ALPHA8 + DEPTH_COMPONENT32F) is incomplete");
  checkGl("render target");
  mState->targets.push_back(t);
  return static_cast<int>(mState->targets.size()) - 1;
}

void GlSceneRenderer::upload(std::span<const raster::DrawItem> draws) {
  for (const raster::DrawItem& d : draws)
    if (d.positions && d.indices && d.triangleCount) mState->mesh(d);
}

void GlSceneRenderer::drawView(int target, const raster::View& view, std::span<const raster::DrawItem> draws) {
  State& s = *mState;
  const State::Target& t = s.targets.at(size_t(target));
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glViewport(0, 0, t.width, t.height);
  glClearColor(view.clearColour.r, view.clearColour.g, view.clearColour.b, view.clearColour.a);  // linear
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const raster::Lights& l = view.lights;
  glUniform3fv(s.ambient, 1, &l.ambient.x);
  const float len = glm::length(l.directional.towardsLight);
  const bool hasDirectional = nonZero(l.directional.colour) && len > 0.0f && std::isfinite(len);
  glUniform1i(s.hasDirectional, hasDirectional ? 1 : 0);
  const Vec3f towards = hasDirectional ? l.directional.towardsLight / len : Vec3f(0.0f, 0.0f, 1.0f);
  glUniform3fv(s.directionalTowards, 1, &towards.x);
  glUniform3fv(s.directionalColour, 1, &l.directional.colour.x);
  glUniform1i(s.hasPoint, nonZero(l.point.colour) ? 1 : 0);
  glUniform3fv(s.pointPosition, 1, &l.point.position.x);
  glUniform3fv(s.pointColour, 1, &l.point.colour.x);

  const Mat4d clipFromEye(view.clipFromEye);
  int cull = -1, frontFace = -1;  // GL state as last set (-1: unknown)
  for (const raster::DrawItem& d : draws) {
    if (!d.positions || !d.indices || d.triangleCount == 0) continue;
    const State::Mesh& m = s.mesh(d);
    const Mat4f clipFromModel = d.clipFromModel ? *d.clipFromModel : Mat4f(clipFromEye * Mat4d(d.eyeFromModel));
    glUniformMatrix4fv(s.clipFromModel, 1, GL_FALSE, &clipFromModel[0][0]);
    glUniformMatrix4fv(s.eyeFromModel, 1, GL_FALSE, &d.eyeFromModel[0][0]);
    glUniformMatrix3fv(s.eyeNormalFromModel, 1, GL_FALSE, &d.eyeNormalFromModel[0][0]);
    const raster::Material& mat = d.material;
    glUniform4fv(s.baseColour, 1, &mat.baseColour.x);
    glUniform1f(s.specular, mat.specular);
    glUniform1f(s.shininess, mat.shininess);
    glUniform1i(s.unlit, mat.unlit ? 1 : 0);
    const int wantCull = mat.doubleSided ? 0 : 1;
    if (wantCull != cull) {
      if (wantCull) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
      cull = wantCull;
    }
    const int wantFront = d.mirrored ? 1 : 0;  // mirrored instances: clockwise fronts
    if (wantFront != frontFace) {
      glFrontFace(d.mirrored ? GL_CW : GL_CCW);
      frontFace = wantFront;
    }
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, GLsizei(d.triangleCount) * 3, GL_UNSIGNED_INT, nullptr);
  }
}

void GlSceneRenderer::finish() { glFinish(); }

void GlSceneRenderer::releaseMeshes() {
  for (auto& [key, m] : mState->meshes) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.positions);
    if (m.normals) glDeleteBuffers(1, &m.normals);
    glDeleteBuffers(1, &m.indices);
  }
  mState->meshes.clear();
}

void GlSceneRenderer::readBack(int target, raster::Target& out) {
  State& s = *mState;
  const State::Target& t = s.targets.at(size_t(target));
  out.resize(t.width, t.height);
  const size_t w = size_t(t.width), h = size_t(t.height);
  s.rowColour.resize(w * h);
  s.rowDepth.resize(w * h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glDisable(GL_FRAMEBUFFER_SRGB);  // read the stored sRGB codes as they are
  glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, s.rowColour.data());
  glReadPixels(0, 0, t.width, t.height, GL_DEPTH_COMPONENT, GL_FLOAT, s.rowDepth.data());
  glEnable(GL_FRAMEBUFFER_SRGB);
  checkGl("read-back");
  for (size_t y = 0; y < h; ++y) {
    const size_t from = (h - 1 - y) * w;  // GL row 0 is the bottom, cavern's the top
    std::memcpy(&out.colour[y * w], &s.rowColour[from], w * sizeof(uint32_t));
    std::memcpy(&out.depth[y * w], &s.rowDepth[from], w * sizeof(float));
  }
}

}  // namespace cavern::bench
