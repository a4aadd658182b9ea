// Where finished frames go: windows on the display's outputs, or image files when headless.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cavern/display/OutputConfig.h"
#include "cavern/frame/FrameRenderer.h"

namespace cavern {

// Keys the frame loop and alignment mode react to (window presenters map their toolkit's codes).
enum class Key : uint8_t {
  W, A, S, D, Q, E, C, Space, Shift, Left, Right, Up, Down, Tab, Escape,
  F1, F2, F3, F4, F5, O, P, I, K, L, M, G, Minus, Plus, Count
};

// What the user did since the previous poll (windowed presenters; headless ones return nothing).
struct PresentInput {
  std::vector<Key> pressed;     // keys pressed since the previous poll, in order
  std::vector<Key> held;        // keys down now
  double mouseDx = 0.0;         // cursor motion since the previous poll, window pixels
  double mouseDy = 0.0;
  bool mouseLeft = false;       // button states now
  bool mouseRight = false;
  bool closeRequested = false;  // a window was closed or Escape was pressed
};

struct PresentTiming {
  double presentMs = 0.0;  // upload + draw + swap (or image write), wall clock
  bool vsync = false;      // the swap waited for vertical sync
};

// Cold-boundary interface: one virtual call per frame, never in a hot loop.
class Presenter {
public:
  virtual ~Presenter() = default;
  // Shows every wall and eye of `frame` (views index DisplayConfig::walls) as the outputs say;
  // returns once the frame is handed to the display (buffers swapped) or written.
  virtual PresentTiming present(const Frame& frame, uint64_t frameNumber) = 0;
  virtual PresentInput poll() { return {}; }
  virtual std::string describe() const = 0;
  // Switches the stereo packing at run time, of every output (output < 0) or of one output
  // (index into its outputs, DisplayConfig::outputs.windows order). A packing an output cannot
  // show (quad_buffer without a stereo visual) is replaced by that output's fallback. Returns one
  // line per output changed saying what it shows now (and why, where it fell back).
  virtual std::string setPacking(StereoPacking packing, int output = -1) {
    (void)packing;
    (void)output;
    return {};
  }
  // Exchanges the eyes of every output at run time (alignment mode's "swap eyes").
  virtual void setSwapEyes(bool swap) { (void)swap; }
};

}  // namespace cavern
