// The display's outputs: which windows (or monitors) show which walls, and how each is packed for stereo.
#pragma once

#include "cavern/display/ConfigSection.h"

namespace cavern {

// The root "outputs" section of a display config (absent: one headless image per wall).
// Placeholder until the presentation work lands: the section must be an empty object.
struct OutputsConfig {
  bool given = false;  // the config had an "outputs" section
};

// Reads the "outputs" section; throws InputError naming file, line and field on any error.
OutputsConfig readOutputsSection(const JsonValue& section, const ConfigSectionContext& where);

}  // namespace cavern
