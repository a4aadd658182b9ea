// Tracking options of a display: filtering, prediction, staleness and tracker calibration beyond the viewer's poses.
#pragma once

#include "cavern/display/ConfigSection.h"

namespace cavern {

// The root "tracking" section of a display config (absent: the defaults).
// Placeholder until the tracking work lands: the section must be an empty object.
struct TrackingConfig {
  bool given = false;  // the config had a "tracking" section
};

// Reads the "tracking" section; throws InputError naming file, line and field on any error.
TrackingConfig readTrackingSection(const JsonValue& section, const ConfigSectionContext& where);

}  // namespace cavern
