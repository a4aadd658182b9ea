// Demo: a fish-tank desktop viewer (one monitor, head-tracked stereo) that marks what the wand points at; public API only.
#include <cstdio>

#include "DemoArgs.h"
#include "cavern/app/AppRuntime.h"
#include "cavern/base/Error.h"
#include "cavern/scene/Shapes.h"

namespace {

// Puts a small marker where the wand's ray meets the scene, and tints the mesh it points at.
class FishTankViewer final : public cavern::Application {
public:
  void init(cavern::AppContext& ctx) override {
    cavern::Mesh marker = cavern::makeSphere(0.006, 16, 8);
    cavern::SceneMaterial red;
    red.name = "marker";
    red.baseColour = cavern::Vec4f(1.0f, 0.1f, 0.1f, 1.0f);
    red.unlit = true;
    marker.material = ctx.edits.addMaterial(red);
    mMarkerMesh = ctx.edits.addMesh(std::move(marker));
    mMarker = ctx.edits.addInstance(mMarkerMesh, cavern::Mat4d(0.0), "wandMarker");
  }

  void update(const cavern::AppFrame& f, cavern::SceneEdits& edits) override {
    if (!f.wand.hit) {
      edits.setTransform(mMarker, cavern::Mat4d(0.0));  // nothing hit: the marker is hidden
      return;
    }
    // The hit point is in the room (the scene as rendered); instances are placed in the scene.
    const cavern::Vec3d p = f.navigation.sceneFromRoomPoint(f.wand.hit->point);
    edits.setTransform(mMarker, glm::translate(cavern::Mat4d(1.0), p));
    ++mFramesOnTarget;
  }

  void shutdown() override { std::printf("fish-tank viewer: the wand was on the scene in %d frames\n", mFramesOnTarget); }

private:
  int mMarkerMesh = -1;
  cavern::InstanceHandle mMarker = cavern::NO_INSTANCE;
  int mFramesOnTarget = 0;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    cavern::AppOptions o;
    o.title = "fish-tank viewer";
    o.out = "fishtank_out";
    demo::Choices c;
    c.display = CAVERN_SOURCE_DIR "/display_configs/fishtank.json";
    if (!demo::parse(argc, argv, o, c, "usage: demo_fishtank_viewer [options]\n")) return 2;
    demo::start(o, c);
    // The scene fills a 25 cm box just behind the monitor's centre.
    cavern::Placement place;
    place.boxSize = 0.25;
    place.roomUp = o.display.up;
    const cavern::Screen& s = o.display.walls.front().screen;
    place.boxCentre = s.centre() - 0.15 * glm::normalize(glm::cross(s.lowerRight - s.lowerLeft, s.upperLeft - s.lowerLeft));
    o.scene = c.scene.empty() ? cavern::makeDefaultScene(o.display.up) : cavern::loadGltf(c.scene, place);
    FishTankViewer app;
    return cavern::runApplication(app, std::move(o));
  } catch (const cavern::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
