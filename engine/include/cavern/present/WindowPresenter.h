// Presents frames in GLFW windows, one per output of the display config: the CPU-composed image
// of each output uploaded as a texture and drawn 1:1, vsync where offered, keys and mouse mapped.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cavern/present/Presenter.h"
#include "cavern/present/StereoPacking.h"

namespace cavern {

struct WindowPresenterOptions {
  std::optional<StereoPacking> packing;  // every window's packing (overrides the config)
  std::optional<bool> vsync;             // every window's vsync (overrides the config)
  bool captureBeforeSwap = false;        // read each window's back buffer(s) back before the swap
                                         // (tests; costs a glReadPixels per window and frame)
  // Fallbacks, driver limits and other notes as they happen (default: written to stderr).
  std::function<void(const std::string&)> log;
};

// Use it from the thread that made it (GLFW: the process's main thread).
class WindowPresenter final : public Presenter {
public:
  ~WindowPresenter() override;
  WindowPresenter(const WindowPresenter&) = delete;
  WindowPresenter& operator=(const WindowPresenter&) = delete;

  PresentTiming present(const Frame& frame, uint64_t frameNumber) override;
  PresentInput poll() override;
  std::string describe() const override;
  std::string setPacking(StereoPacking packing, int output = -1) override;
  void setSwapEyes(bool swap) override;

  int windowCount() const noexcept;
  // The window's output as resolved from the config (packing: the one asked for; size: fitted to
  // the framebuffer where a fullscreen mode differs).
  const WindowOutput& output(int window) const;
  // What the window shows now: the asked packing, or its fallback where the driver lacks it.
  StereoPacking shownPacking(int window) const;
  // Whether the window got a quad-buffered (stereo) visual.
  bool quadBuffered(int window) const;
  // Whether the window's swaps wait for vertical sync (asked and offered by the driver).
  bool vsyncActive(int window) const;
  // The window's top-left on the virtual screen, as the window system reports it now.
  std::pair<int, int> screenPosition(int window) const;
  // captureBeforeSwap only: the pixels drawn for the last frame, read back from the back buffer
  // before the swap (row 0 = top); Eye::Right: the right back buffer of a quad-buffered window.
  const Rgba8Image& capture(int window, Eye buffer = Eye::Left) const;
  // Every note logged so far (fallbacks, vsync not offered, ...).
  const std::vector<std::string>& notes() const noexcept;

private:
  struct Impl;
  explicit WindowPresenter(std::unique_ptr<Impl> impl);
  friend std::unique_ptr<WindowPresenter> makeWindowPresenter(const DisplayConfig&, const WindowPresenterOptions&);
  std::unique_ptr<Impl> mImpl;
};

// Opens the windows the display's outputs describe (DisplayConfig::outputs; absent: one window per
// wall). Throws Error when no window system is reachable (DISPLAY unset: says so), when a
// fullscreen output names a monitor that is not connected (the message lists those that are), or
// when a window cannot be created. A quad_buffer output without a stereo visual falls back to its
// "fallback" packing, with a note saying so. A fullscreen output whose monitor keeps a mode other
// than the output's size is fitted to the mode (window and viewports scaled, so packings still
// work on screen pixels), with a note. Vsync not offered by the driver (Xvfb): a note, no wait.
std::unique_ptr<WindowPresenter> makeWindowPresenter(const DisplayConfig& display,
                                                     const WindowPresenterOptions& options = {});

// The names of the monitors the window system reports (GLFW), primary first. Throws Error when
// no window system is reachable.
std::vector<std::string> monitorNames();

}  // namespace cavern
