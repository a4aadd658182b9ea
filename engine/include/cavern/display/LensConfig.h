// A head-attached wall's lens: the distortion pre-warp and chromatic aberration its image needs.
#pragma once

#include "cavern/display/ConfigSection.h"

namespace cavern {

// A wall's "lens" section (HMD-style displays). Placeholder until the HMD work lands: the section
// must be an empty object.
struct LensConfig {
  bool given = false;
};

// Reads a wall's "lens" section; throws InputError naming file, line and field on any error.
LensConfig readLensSection(const JsonValue& section, const ConfigSectionContext& where);

}  // namespace cavern
