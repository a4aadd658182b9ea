// EGL set-up: Mesa surfaceless platform, no config, no surface; GL 4.5 core, made current.
#include "EglContext.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace cavern::bench {

namespace {

std::string eglErrorText(const char* what) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " (EGL error 0x%04x)", static_cast<unsigned>(eglGetError()));
  return std::string(what) + buf;
}

}  // namespace

EglContext::EglContext(int threads) {
  // Mesa reads these when the driver is loaded (eglInitialize): force the software path and
  // give llvmpipe the same thread count as cavern.
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);

  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string ext = clientExtensions ? clientExtensions : "";
  if (ext.find("EGL_MESA_platform_surfaceless") == std::string::npos)
    throw std::runtime_error("EGL has no EGL_MESA_platform_surfaceless (is Mesa's libegl-mesa0 installed?)");
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) throw std::runtime_error("EGL has no eglGetPlatformDisplayEXT");
  EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) throw std::runtime_error(eglErrorText("eglGetPlatformDisplayEXT(surfaceless) failed"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) throw std::runtime_error(eglErrorText("eglInitialize failed"));
  mDisplay = display;
  try {
    createContext();
  } catch (...) {
    eglTerminate(display);
    mDisplay = nullptr;
    throw;
  }
}

void EglContext::createContext() {
  EGLDisplay display = mDisplay;
  const char* displayExtensions = eglQueryString(display, EGL_EXTENSIONS);
  const std::string dext = displayExtensions ? displayExtensions : "";
  if (dext.find("EGL_KHR_surfaceless_context") == std::string::npos ||
      dext.find("EGL_KHR_no_config_context") == std::string::npos)
    throw std::runtime_error("EGL display lacks EGL_KHR_surfaceless_context / EGL_KHR_no_config_context");
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglErrorText("eglBindAPI(EGL_OPENGL_API) failed"));
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) throw std::runtime_error(eglErrorText("eglCreateContext(GL 4.5 core) failed"));
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    const std::string what = eglErrorText("eglMakeCurrent(surfaceless) failed");
    eglDestroyContext(display, context);
    throw std::runtime_error(what);
  }
  mContext = context;
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  mRenderer = renderer ? renderer : "";
  mVersion = version ? version : "";
}

EglContext::~EglContext() {
  if (!mDisplay) return;
  eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (mContext) eglDestroyContext(mDisplay, mContext);
  eglTerminate(mDisplay);
}

}  // namespace cavern::bench
