// An offscreen OpenGL 4.5 core context on Mesa's software rasterizer (EGL, surfaceless platform).
#pragma once

#include <string>

namespace cavern::bench {

// Creates and makes current a surfaceless desktop GL 4.5 core context. Sets
// LIBGL_ALWAYS_SOFTWARE=1 and LP_NUM_THREADS=threads in the environment first (Mesa reads them
// when the driver loads, i.e. at eglInitialize). Throws std::runtime_error with what is missing
// when EGL, the surfaceless platform or the context cannot be had.
class EglContext {
public:
  explicit EglContext(int threads);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  const std::string& renderer() const noexcept { return mRenderer; }  // GL_RENDERER
  const std::string& version() const noexcept { return mVersion; }    // GL_VERSION
  bool isLlvmpipe() const noexcept { return mRenderer.find("llvmpipe") != std::string::npos; }

private:
  void createContext();  // on the initialized mDisplay: context, made current, strings read

  void* mDisplay = nullptr;  // EGLDisplay
  void* mContext = nullptr;  // EGLContext
  std::string mRenderer, mVersion;
};

}  // namespace cavern::bench
