// GLFW windows per output: each output's image composed on the CPU, uploaded as a texture and
// drawn 1:1 with legacy OpenGL (any GL 1.2 driver: Mesa llvmpipe under Xvfb included).
#include "cavern/present/WindowPresenter.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "cavern/base/Error.h"

namespace cavern {

namespace {

// GLFW is process-wide: initialized by the first user, terminated with the last.
int gGlfwUsers = 0;
std::string gGlfwLastError;

void onGlfwError(int code, const char* description) {
  gGlfwLastError = std::string(description ? description : "unknown error") + " (GLFW error 0x";
  char hex[16];
  std::snprintf(hex, sizeof hex, "%X", static_cast<unsigned>(code));
  gGlfwLastError += std::string(hex) + ")";
}

std::string lastGlfwError() { return gGlfwLastError.empty() ? "no reason given" : gGlfwLastError; }

void acquireGlfw() {
  if (gGlfwUsers == 0) {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!x11 || !*x11) && (!wayland || !*wayland))
      throw Error("cannot open windows: DISPLAY is not set, so there is no window system to open them on; "
                  "run on a desktop, start an X server (e.g. `Xvfb :77 -screen 0 1920x1200x24 &` and "
                  "`export DISPLAY=:77`), or present headless to images");
    glfwSetErrorCallback(onGlfwError);
    gGlfwLastError.clear();
    // An X server resets when its last client leaves (unless started with -noreset) and refuses
    // connections meanwhile: try again for up to a second before giving up.
    bool ready = glfwInit();
    for (int attempt = 0; !ready && attempt < 20; ++attempt) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      gGlfwLastError.clear();
      ready = glfwInit();
    }
    if (!ready)
      throw Error("cannot open windows: GLFW could not reach the window system (DISPLAY=" +
                  std::string(x11 ? x11 : "") + "): " + lastGlfwError());
  }
  ++gGlfwUsers;
}

void releaseGlfw() {
  if (--gGlfwUsers == 0) glfwTerminate();
}

struct GlfwUse {
  GlfwUse() { acquireGlfw(); }
  ~GlfwUse() { releaseGlfw(); }
  GlfwUse(const GlfwUse&) = delete;
  GlfwUse& operator=(const GlfwUse&) = delete;
};

std::optional<Key> mapKey(int key) {
  switch (key) {
    case GLFW_KEY_W: return Key::W;
    case GLFW_KEY_A: return Key::A;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_D: return Key::D;
    case GLFW_KEY_Q: return Key::Q;
    case GLFW_KEY_E: return Key::E;
    case GLFW_KEY_C: return Key::C;
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT: return Key::Shift;
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_F1: return Key::F1;
    case GLFW_KEY_F2: return Key::F2;
    case GLFW_KEY_F3: return Key::F3;
    case GLFW_KEY_F4: return Key::F4;
    case GLFW_KEY_F5: return Key::F5;
    case GLFW_KEY_O: return Key::O;
    case GLFW_KEY_P: return Key::P;
    case GLFW_KEY_I: return Key::I;
    case GLFW_KEY_K: return Key::K;
    case GLFW_KEY_L: return Key::L;
    case GLFW_KEY_M: return Key::M;
    case GLFW_KEY_G: return Key::G;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return Key::Minus;
    case GLFW_KEY_EQUAL:  // "+" is shift-"=" on most layouts
    case GLFW_KEY_KP_ADD: return Key::Plus;
    default: return std::nullopt;
  }
}

// Every GLFW key that maps to a cavern Key, for the "held" poll.
constexpr int MAPPED_KEYS[] = {
    GLFW_KEY_W, GLFW_KEY_A, GLFW_KEY_S, GLFW_KEY_D, GLFW_KEY_Q, GLFW_KEY_E, GLFW_KEY_C, GLFW_KEY_SPACE,
    GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT, GLFW_KEY_LEFT, GLFW_KEY_RIGHT, GLFW_KEY_UP, GLFW_KEY_DOWN,
    GLFW_KEY_TAB, GLFW_KEY_ESCAPE, GLFW_KEY_F1, GLFW_KEY_F2, GLFW_KEY_F3, GLFW_KEY_F4, GLFW_KEY_F5,
    GLFW_KEY_O, GLFW_KEY_P, GLFW_KEY_I, GLFW_KEY_K, GLFW_KEY_L, GLFW_KEY_M, GLFW_KEY_G, GLFW_KEY_MINUS,
    GLFW_KEY_KP_SUBTRACT, GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD};

std::vector<std::string> listMonitors() {
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  std::vector<std::string> names;
  GLFWmonitor* primary = glfwGetPrimaryMonitor();
  if (primary) names.emplace_back(glfwGetMonitorName(primary) ? glfwGetMonitorName(primary) : "");
  for (int i = 0; i < count; ++i)
    if (monitors[i] != primary) names.emplace_back(glfwGetMonitorName(monitors[i]) ? glfwGetMonitorName(monitors[i]) : "");
  return names;
}

// Fits `out` to a framebuffer of fw x fh (a fullscreen mode that differs from the size asked):
// the window and its viewports scale, so packings still work on screen pixels (interleaving
// stays one screen row or column per eye instead of being stretched by the GPU).
void fitOutputTo(WindowOutput& out, int fw, int fh) {
  const int cw = out.canvasWidth(), ch = out.canvasHeight();
  out.width = fw;
  out.height = fh;
  const int ncw = out.canvasWidth(), nch = out.canvasHeight();
  auto scale = [](int v, int from, int to) {
    return static_cast<int>((static_cast<int64_t>(v) * to + from / 2) / from);
  };
  for (OutputViewport& vp : out.walls) {
    const int x1 = scale(vp.x + vp.width, cw, ncw), y1 = scale(vp.y + vp.height, ch, nch);
    vp.x = scale(vp.x, cw, ncw);
    vp.y = scale(vp.y, ch, nch);
    vp.width = std::max(x1 - vp.x, 0);
    vp.height = std::max(y1 - vp.y, 0);
  }
}

std::string quotedNames(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
  return s;
}

}  // namespace

struct WindowPresenter::Impl {
  struct Window {
    WindowOutput output;          // as resolved; packing = the one asked for
    StereoPacking shown = StereoPacking::Mono;
    GLFWwindow* handle = nullptr;
    bool quadBuffered = false;
    bool vsyncOffered = false;
    bool vsyncActive = false;
    int framebufferWidth = 0, framebufferHeight = 0;
    GLuint textures[2] = {0, 0};  // left (or only) and right (quad-buffer) images
    int textureWidth = 0, textureHeight = 0;
    Rgba8Image image[2];          // the composed images
    Rgba8Image captured[2];       // read back before the swap
  };

  GlfwUse glfw;
  WindowPresenterOptions options;
  std::vector<Window> windows;
  Rgba8Image canvas;
  bool swapEyes = false;
  std::vector<std::string> notes;
  // Input gathered by the callbacks between polls.
  std::vector<Key> pressed;
  bool escape = false;
  double mouseX = 0, mouseY = 0, mouseDx = 0, mouseDy = 0;
  bool mouseSeen = false;

  void note(const std::string& message) {
    notes.push_back(message);
    if (options.log) options.log(message);
    else std::fprintf(stderr, "cavern: %s\n", message.c_str());
  }

  ~Impl() {
    for (Window& w : windows) {
      if (!w.handle) continue;
      glfwMakeContextCurrent(w.handle);
      glDeleteTextures(2, w.textures);
      glfwDestroyWindow(w.handle);
    }
  }

  static Impl* of(GLFWwindow* handle) { return static_cast<Impl*>(glfwGetWindowUserPointer(handle)); }

  static void onKey(GLFWwindow* handle, int key, int, int action, int) {
    Impl* self = of(handle);
    if (!self || action != GLFW_PRESS) return;
    if (auto k = mapKey(key)) self->pressed.push_back(*k);
    if (key == GLFW_KEY_ESCAPE) self->escape = true;
  }

  static void onCursor(GLFWwindow* handle, double x, double y) {
    Impl* self = of(handle);
    if (!self) return;
    if (self->mouseSeen) {
      self->mouseDx += x - self->mouseX;
      self->mouseDy += y - self->mouseY;
    }
    self->mouseSeen = true;
    self->mouseX = x;
    self->mouseY = y;
  }

  // The packing window w shows when `asked` is wanted (quad-buffer needs the stereo visual).
  StereoPacking showable(const Window& w, StereoPacking asked, std::string* why) const {
    if (asked == StereoPacking::QuadBuffer && !w.quadBuffered) {
      if (why)
        *why = "window \"" + w.output.name +
               "\": quad_buffer asked, but the driver gave no quad-buffered (stereo) visual; showing its fallback " +
               std::string(packingName(w.output.fallback)) + " instead";
      return w.output.fallback;
    }
    return asked;
  }

  void open(const DisplayConfig& display) {
    OutputsConfig outputs = resolvedOutputs(display);
    std::vector<std::string> monitorList = listMonitors();
    for (WindowOutput& out : outputs.windows) {
      if (options.packing) out.packing = *options.packing;
      if (options.vsync) out.vsync = *options.vsync;
    }
    int lastVsync = -1;
    for (std::size_t i = 0; i < outputs.windows.size(); ++i)
      if (outputs.windows[i].vsync) lastVsync = static_cast<int>(i);

    for (std::size_t i = 0; i < outputs.windows.size(); ++i) {
      Window w;
      w.output = outputs.windows[i];
      const WindowOutput& out = w.output;
      GLFWmonitor* monitor = nullptr;
      if (out.fullscreen) {
        if (out.monitor.empty()) {
          monitor = glfwGetPrimaryMonitor();
        } else {
          int count = 0;
          GLFWmonitor** monitors = glfwGetMonitors(&count);
          for (int m = 0; m < count && !monitor; ++m)
            if (const char* name = glfwGetMonitorName(monitors[m]); name && out.monitor == name) monitor = monitors[m];
        }
        if (!monitor)
          throw Error(display.file + ": " + out.path + ": window \"" + out.name + "\" is fullscreen on monitor \"" +
                      (out.monitor.empty() ? std::string("(primary)") : out.monitor) +
                      "\", which is not connected; the monitors connected are " + quotedNames(monitorList) +
                      "; name one of them in \"monitor\", or make the window windowed");
      }
      glfwDefaultWindowHints();
      glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
      glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
      glfwWindowHint(GLFW_DECORATED, GLFW_FALSE);
      glfwWindowHint(GLFW_FOCUS_ON_SHOW, GLFW_FALSE);
      glfwWindowHint(GLFW_AUTO_ICONIFY, GLFW_FALSE);
      glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
      glfwWindowHint(GLFW_DEPTH_BITS, 0);
      glfwWindowHint(GLFW_STENCIL_BITS, 0);
      const bool wantQuad = out.packing == StereoPacking::QuadBuffer;
      if (wantQuad) glfwWindowHint(GLFW_STEREO, GLFW_TRUE);
      const std::string title = "cavern: " + out.name;
      gGlfwLastError.clear();
      w.handle = glfwCreateWindow(out.width, out.height, title.c_str(), monitor, nullptr);
      bool fellBack = false;
      if (!w.handle && wantQuad) {
        fellBack = true;
        const std::string reason = lastGlfwError();
        glfwWindowHint(GLFW_STEREO, GLFW_FALSE);
        gGlfwLastError.clear();
        w.handle = glfwCreateWindow(out.width, out.height, title.c_str(), monitor, nullptr);
        if (w.handle)
          note("window \"" + out.name + "\": quad_buffer asked, but the driver offers no quad-buffered (stereo) " +
               "visual (" + reason + "); showing its fallback " + std::string(packingName(out.fallback)) + " instead");
      }
      if (!w.handle)
        throw Error(display.file + ": " + out.path + ": cannot create window \"" + out.name + "\" (" +
                    std::to_string(out.width) + " x " + std::to_string(out.height) + "): " + lastGlfwError());
      glfwSetWindowUserPointer(w.handle, this);
      glfwSetKeyCallback(w.handle, onKey);
      glfwSetCursorPosCallback(w.handle, onCursor);
      if (!monitor && out.position) glfwSetWindowPos(w.handle, out.position->first, out.position->second);
      glfwShowWindow(w.handle);
      glfwMakeContextCurrent(w.handle);
      GLboolean stereo = GL_FALSE;
      glGetBooleanv(GL_STEREO, &stereo);
      w.quadBuffered = wantQuad && stereo == GL_TRUE;
      if (wantQuad && !w.quadBuffered && !fellBack)
        note("window \"" + out.name + "\": quad_buffer asked, but the visual has no right back buffer; showing its "
             "fallback " + std::string(packingName(out.fallback)) + " instead");
      w.shown = showable(w, out.packing, nullptr);
      w.vsyncOffered = glfwExtensionSupported("GLX_EXT_swap_control") || glfwExtensionSupported("GLX_MESA_swap_control") ||
                       glfwExtensionSupported("GLX_SGI_swap_control") || glfwExtensionSupported("WGL_EXT_swap_control");
      w.vsyncActive = out.vsync && w.vsyncOffered;
      if (out.vsync && !w.vsyncOffered)
        note("window \"" + out.name + "\": vsync asked, but the driver offers no swap control; swapping without it");
      // Only the last vsync window waits for the vertical blank, so N windows cost one wait, not N.
      glfwSwapInterval(w.vsyncActive && static_cast<int>(i) == lastVsync ? 1 : 0);
      glfwGetFramebufferSize(w.handle, &w.framebufferWidth, &w.framebufferHeight);
      if (w.framebufferWidth != out.width || w.framebufferHeight != out.height) {
        note("window \"" + out.name + "\": asked for " + std::to_string(out.width) + " x " + std::to_string(out.height) +
             ", got a framebuffer of " + std::to_string(w.framebufferWidth) + " x " +
             std::to_string(w.framebufferHeight) + " (the monitor's mode); its viewports are scaled to it");
        if (w.framebufferWidth > 0 && w.framebufferHeight > 0) fitOutputTo(w.output, w.framebufferWidth, w.framebufferHeight);
      }
      glGenTextures(2, w.textures);
      for (GLuint tex : w.textures) {
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, out.width, out.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      }
      w.textureWidth = out.width;
      w.textureHeight = out.height;
      windows.push_back(std::move(w));
    }
    glfwPollEvents();
  }

  // Draws `image` (row 0 = top) over the whole framebuffer of the current context.
  static void drawImage(Window& w, int slot) {
    const Rgba8Image& image = w.image[slot];
    glBindTexture(GL_TEXTURE_2D, w.textures[slot]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(-1.0f, -1.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(1.0f, -1.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(1.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(-1.0f, 1.0f);
    glEnd();
  }

  static void readBack(const Window& w, Rgba8Image& out) {
    const int fw = w.framebufferWidth, fh = w.framebufferHeight;
    out.resize(fw, fh);
    std::vector<uint32_t> rows(static_cast<std::size_t>(fw) * fh);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    for (int y = 0; y < fh; ++y)
      for (int x = 0; x < fw; ++x)
        out.pixels[static_cast<std::size_t>(y) * fw + x] = rows[static_cast<std::size_t>(fh - 1 - y) * fw + x] | 0xFF000000u;
  }

  PresentTiming present(const Frame& frame, uint64_t frameNumber) {
    const auto t0 = std::chrono::steady_clock::now();
    PresentTiming timing;
    for (Window& w : windows) {
      const WindowOutput& out = w.output;
      int sx = 0, sy = 0;
      glfwGetWindowPos(w.handle, &sx, &sy);
      PackingState state{w.shown, out.firstEye, out.swapEyes != swapEyes, frameNumber};
      const bool quad = w.shown == StereoPacking::QuadBuffer;
      if (quad) state.packing = StereoPacking::LeftOnly;
      composeOutput(out, state, frame, sx, sy, canvas, w.image[0]);
      if (quad) {
        state.packing = StereoPacking::RightOnly;
        composeOutput(out, state, frame, sx, sy, canvas, w.image[1]);
      }

      glfwMakeContextCurrent(w.handle);
      glfwGetFramebufferSize(w.handle, &w.framebufferWidth, &w.framebufferHeight);
      glViewport(0, 0, w.framebufferWidth, w.framebufferHeight);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glDisable(GL_DEPTH_TEST);
      glDisable(GL_BLEND);
      glDisable(GL_DITHER);
      glDisable(GL_LIGHTING);
      glEnable(GL_TEXTURE_2D);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
      glColor4f(1, 1, 1, 1);
      if (quad) {
        glDrawBuffer(GL_BACK_LEFT);
        drawImage(w, 0);
        glDrawBuffer(GL_BACK_RIGHT);
        drawImage(w, 1);
      } else {
        glDrawBuffer(GL_BACK);
        drawImage(w, 0);
      }
      if (options.captureBeforeSwap) {
        glFinish();
        glReadBuffer(quad ? GL_BACK_LEFT : GL_BACK);
        readBack(w, w.captured[0]);
        if (quad) {
          glReadBuffer(GL_BACK_RIGHT);
          readBack(w, w.captured[1]);
        }
      }
      timing.vsync = timing.vsync || w.vsyncActive;
    }
    for (Window& w : windows) glfwSwapBuffers(w.handle);
    timing.presentMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return timing;
  }

  PresentInput poll() {
    glfwPollEvents();
    PresentInput in;
    in.pressed = std::move(pressed);
    pressed.clear();
    in.mouseDx = mouseDx;
    in.mouseDy = mouseDy;
    mouseDx = mouseDy = 0;
    in.closeRequested = escape;
    escape = false;
    std::array<bool, static_cast<std::size_t>(Key::Count)> held{};
    for (const Window& w : windows) {
      if (glfwWindowShouldClose(w.handle)) in.closeRequested = true;
      for (int key : MAPPED_KEYS)
        if (glfwGetKey(w.handle, key) == GLFW_PRESS)
          if (auto k = mapKey(key)) held[static_cast<std::size_t>(*k)] = true;
      in.mouseLeft = in.mouseLeft || glfwGetMouseButton(w.handle, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
      in.mouseRight = in.mouseRight || glfwGetMouseButton(w.handle, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    }
    for (std::size_t k = 0; k < held.size(); ++k)
      if (held[k]) in.held.push_back(static_cast<Key>(k));
    return in;
  }
};

WindowPresenter::WindowPresenter(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
WindowPresenter::~WindowPresenter() = default;

PresentTiming WindowPresenter::present(const Frame& frame, uint64_t frameNumber) { return mImpl->present(frame, frameNumber); }
PresentInput WindowPresenter::poll() { return mImpl->poll(); }

std::string WindowPresenter::describe() const {
  std::string s = "windows:";
  for (const Impl::Window& w : mImpl->windows) {
    const auto [x, y] = screenPosition(static_cast<int>(&w - mImpl->windows.data()));
    s += " " + w.output.name + " " + std::to_string(w.output.width) + "x" + std::to_string(w.output.height) + "+" +
         std::to_string(x) + "+" + std::to_string(y) + (w.output.fullscreen ? " fullscreen" : "") + " " +
         std::string(packingName(w.shown));
    if (w.shown != w.output.packing) s += " (fallback for " + std::string(packingName(w.output.packing)) + ")";
    s += w.vsyncActive ? " vsync;" : ";";
  }
  return s;
}

std::string WindowPresenter::setPacking(StereoPacking packing, int output) {
  std::string lines;
  for (std::size_t i = 0; i < mImpl->windows.size(); ++i) {
    if (output >= 0 && static_cast<std::size_t>(output) != i) continue;
    Impl::Window& w = mImpl->windows[i];
    w.output.packing = packing;
    std::string why;
    w.shown = mImpl->showable(w, packing, &why);
    if (!why.empty()) mImpl->note(why);
    lines += why.empty() ? w.output.name + ": " + std::string(packingName(w.shown)) : why;
    lines += "\n";
  }
  return lines;
}

void WindowPresenter::setSwapEyes(bool swap) { mImpl->swapEyes = swap; }

int WindowPresenter::windowCount() const noexcept { return static_cast<int>(mImpl->windows.size()); }
const WindowOutput& WindowPresenter::output(int window) const { return mImpl->windows.at(window).output; }
StereoPacking WindowPresenter::shownPacking(int window) const { return mImpl->windows.at(window).shown; }
bool WindowPresenter::quadBuffered(int window) const { return mImpl->windows.at(window).quadBuffered; }
bool WindowPresenter::vsyncActive(int window) const { return mImpl->windows.at(window).vsyncActive; }

std::pair<int, int> WindowPresenter::screenPosition(int window) const {
  int x = 0, y = 0;
  glfwGetWindowPos(mImpl->windows.at(window).handle, &x, &y);
  return {x, y};
}

const Rgba8Image& WindowPresenter::capture(int window, Eye buffer) const {
  return mImpl->windows.at(window).captured[buffer == Eye::Right ? 1 : 0];
}

const std::vector<std::string>& WindowPresenter::notes() const noexcept { return mImpl->notes; }

std::unique_ptr<WindowPresenter> makeWindowPresenter(const DisplayConfig& display, const WindowPresenterOptions& options) {
  auto impl = std::make_unique<WindowPresenter::Impl>();
  impl->options = options;
  impl->open(display);
  return std::unique_ptr<WindowPresenter>(new WindowPresenter(std::move(impl)));
}

std::vector<std::string> monitorNames() {
  GlfwUse use;
  return listMonitors();
}

}  // namespace cavern
