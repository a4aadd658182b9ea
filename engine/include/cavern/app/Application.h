// The application interface: what a CAVE application implements (init, update per frame, shutdown) and what it is given.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>
#include <optional>

#include "cavern/app/SceneEdits.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/ScenePicker.h"
#include "cavern/nav/Navigator.h"
#include "cavern/present/Presenter.h"

namespace cavern {

// Threading contract. init, update and shutdown run on the main thread (the thread that called
// runApplication), never while the renderer's workers render: update of frame k runs after frame
// k-1 was presented and before frame k is rendered. An application changes the scene only
// through SceneEdits (applied between update and the render of the same frame) and never keeps
// references into the Scene across calls. Nothing else of cavern may be called from other
// threads; an application's own threads hand their results to update.

// Given once, before the first frame.
struct AppContext {
  const DisplayConfig& display;
  const Scene& scene;            // as loaded (scene frame = room frame at identity navigation)
  SceneEdits& edits;             // add content here (meshes, materials, instances)
  NavigatorOptions& navigation;  // the navigation's settings (speed, orbit centre, floor, ...)
  NavigationMode& mode;          // the starting navigation mode
};

// The wand: a second tracked body (flystick, VRPN tracker) or, on a desktop, the head's gaze.
struct WandState {
  bool present = false;
  Pose roomFromWand;            // room frame; points along its -z
  uint32_t buttons = 0;         // bit i: button i held (desktop: G = button 0)
  uint32_t pressed = 0;         // bits that went down since the previous frame
  std::optional<PickHit> hit;   // what the wand's ray hits (room frame = the scene as rendered)
  InstanceHandle hitInstance = NO_INSTANCE;
};

// Given every frame.
struct AppFrame {
  uint64_t frame = 0;
  double time = 0.0;            // seconds since the first frame (display times)
  double dt = 0.0;              // seconds since the previous frame (0 for the first)
  Pose roomFromHead;            // the head pose the previous frame was rendered with
  const PresentInput* input = nullptr;  // keys and mouse since the previous frame
  WandState wand;
  NavigationTransform navigation;       // room from scene, after this frame's navigation step
  const Scene* scene = nullptr;         // as last rendered (read only)
  // On a cluster every rank runs update on rank 0's inputs (everything above is rank 0's), so an
  // application whose edits follow from them needs nothing more. What only rank 0 can know (a file
  // or socket it reads, a clock, a random seed) goes through here: rank 0's bytes replace every
  // other rank's. Every rank's update must call it equally often (it is a collective). Without a
  // cluster it leaves the bytes as they are. Rank 0 checks after every frame that all ranks'
  // scenes agree, and ends the job naming the first rank whose scene does not.
  std::function<void(std::vector<uint8_t>& bytes)> shareFromRoot;
  bool clusterRoot = true;              // false on cluster ranks other than 0
};

class Application {
public:
  virtual ~Application() = default;
  virtual void init(AppContext& context) { (void)context; }
  virtual void update(const AppFrame& frame, SceneEdits& edits) {
    (void)frame;
    (void)edits;
  }
  virtual void shutdown() {}
};

}  // namespace cavern
