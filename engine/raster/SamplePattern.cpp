// Sample positions of the anti-aliasing patterns (Direct3D 11 standard sample positions).
#include "cavern/raster/SamplePattern.h"

namespace cavern::raster {

namespace {
constexpr float S = 1.0f / 16.0f;
const Vec2f kOne[1] = {{0.0f, 0.0f}};
const Vec2f kFour[4] = {{-2 * S, -6 * S}, {6 * S, -2 * S}, {-6 * S, 2 * S}, {2 * S, 6 * S}};
const Vec2f kSixteen[16] = {{1 * S, 1 * S},   {-1 * S, -3 * S}, {-3 * S, 2 * S},  {4 * S, -1 * S},
                            {-5 * S, -2 * S}, {2 * S, 5 * S},   {5 * S, 3 * S},   {3 * S, -5 * S},
                            {-2 * S, 6 * S},  {0 * S, -7 * S},  {-4 * S, -6 * S}, {-6 * S, 4 * S},
                            {-8 * S, 0 * S},  {7 * S, -4 * S},  {6 * S, 7 * S},   {-7 * S, -8 * S}};
}  // namespace

std::span<const Vec2f> samplePattern(int samples) noexcept {
  switch (samples) {
    case 1: return kOne;
    case 4: return kFour;
    case 16: return kSixteen;
    default: return {};
  }
}

}  // namespace cavern::raster
