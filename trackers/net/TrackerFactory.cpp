// openTracker / openTrackerDriver: builds the driver and the pose source a TrackerSpec names.
#include "cavern/base/Error.h"
#include "cavern/trackers/ReplaySource.h"
#include "cavern/trackers/TrackerSpec.h"

namespace cavern {

std::unique_ptr<TrackerDriver> openTrackerDriver(const TrackerSpec& spec, MeasurementSink& /*sink*/) {
  switch (spec.kind) {
    case TrackerKind::Replay:
    case TrackerKind::Hid:
      throw InputError("tracker spec '" + spec.text + "'", 0, trackerKindName(spec.kind),
                       "not a network driver; open it with openTracker");
    default: break;
  }
  throw Error(std::string("tracker spec '") + spec.text + "': the " + trackerKindName(spec.kind) +
              " driver is not built yet");
}

std::unique_ptr<PoseSource> openTracker(const TrackerSpec& spec, const TrackerOpenOptions& /*options*/) {
  if (spec.kind == TrackerKind::Replay) return std::make_unique<ReplaySource>(loadHeadTrack(spec.device));
  // ---- hid: HID/USB trackers (helper H): build the HID driver + live source here. ----
  if (spec.kind == TrackerKind::Hid)
    throw Error("tracker spec '" + spec.text + "': hid: trackers are not built into this cavern yet");
  throw Error(std::string("tracker spec '") + spec.text + "': the " + trackerKindName(spec.kind) +
              " driver is not built yet");
}

}  // namespace cavern
