// Scripted keyboard input for headless runs: which keys are held during which frames.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "cavern/present/Presenter.h"

namespace cavern {

// "KEY:FROM-TO[,KEY:FROM-TO...]" (or "KEY:FRAME"): KEY held during frames FROM..TO inclusive,
// pressed on FROM. Keys by name: W A S D Q E C I K L M G O P Tab Space Shift Left Right Up Down
// Minus Plus F1..F5 Escape. Throws Error naming the bad part.
std::function<PresentInput(uint64_t frame)> parseKeyScript(const std::string& script);

// The key named `name` (as above), or Key::Count when there is none.
Key keyByName(const std::string& name) noexcept;

}  // namespace cavern
