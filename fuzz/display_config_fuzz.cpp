// Fuzz target for cavern's display-config JSON reader: any input is either a config or an InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"

namespace {

bool finite(const cavern::Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const cavern::DisplayConfig cfg = cavern::parseDisplayConfig(text, "fuzz.json");
    // A config that loads is usable: walls with finite, non-degenerate screens and pixels.
    if (cfg.walls.empty()) std::abort();
    for (const auto& w : cfg.walls) {
      if (w.pixelWidth <= 0 || w.pixelHeight <= 0) std::abort();
      if (!finite(w.screen.lowerLeft) || !(w.screen.width > 0) || !(w.screen.height > 0)) std::abort();
    }
    // Its written form reads back.
    (void)cavern::parseDisplayConfig(cavern::writeDisplayConfigJson(cfg), "fuzz-written.json");
  } catch (const cavern::InputError&) {
    // the documented way to reject a bad file
  }
  return 0;
}
