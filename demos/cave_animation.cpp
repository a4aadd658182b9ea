// Demo: a CAVE application that animates its scene (an orbiting ring of cubes), highlights what the wand points at and grabs it with a button; public API only.
#include <cmath>
#include <cstdio>
#include <vector>

#include "DemoArgs.h"
#include "cavern/app/AppRuntime.h"
#include "cavern/base/Error.h"
#include "cavern/scene/Shapes.h"

namespace {

class CaveAnimation final : public cavern::Application {
public:
  void init(cavern::AppContext& ctx) override {
    cavern::SceneMaterial cube;
    cube.name = "orbitingCube";
    cube.baseColour = cavern::Vec4f(0.2f, 0.6f, 0.95f, 1.0f);
    cube.specular = 0.4f;
    cube.shininess = 32.0f;
    mCubeMaterial = ctx.edits.addMaterial(cube);
    cavern::SceneMaterial lit = cube;
    lit.name = "highlighted";
    lit.baseColour = cavern::Vec4f(1.0f, 0.55f, 0.1f, 1.0f);
    mHighlightMaterial = ctx.edits.addMaterial(lit);
    // Two meshes of the same box: the highlighted cube is switched to the second.
    cavern::Mesh box = cavern::makeBox(cavern::Vec3d(0.07));
    box.material = mCubeMaterial;
    cavern::Mesh litBox = box;
    litBox.material = mHighlightMaterial;
    mBox = ctx.edits.addMesh(std::move(box));
    mLitBox = ctx.edits.addMesh(std::move(litBox));
    for (int i = 0; i < CUBES; ++i) mCubes.push_back(ctx.edits.addInstance(mBox, placement(i, 0.0), "cube"));
    mUp = cavern::upVector(ctx.display.up);
  }

  void update(const cavern::AppFrame& f, cavern::SceneEdits& edits) override {
    // Grab: the cube the wand points at when button 0 goes down follows the wand until released.
    if ((f.wand.pressed & 1u) && f.wand.hitInstance != cavern::NO_INSTANCE) {
      for (std::size_t i = 0; i < mCubes.size(); ++i)
        if (mCubes[i] == f.wand.hitInstance) {
          mGrabbed = static_cast<int>(i);
          const cavern::Mat4d sceneFromWand = glm::inverse(f.navigation.roomFromScene()) * poseMatrix(f.wand.roomFromWand);
          mWandFromCube = glm::inverse(sceneFromWand) * *edits.sceneFromModel(mCubes[i]);
        }
    }
    if (!(f.wand.buttons & 1u)) mGrabbed = -1;
    for (int i = 0; i < CUBES; ++i) {
      cavern::Mat4d m = placement(i, f.time);
      if (i == mGrabbed) m = glm::inverse(f.navigation.roomFromScene()) * poseMatrix(f.wand.roomFromWand) * mWandFromCube;
      const bool pointed = f.wand.hitInstance == mCubes[i];
      // Switching a cube's mesh re-adds it (a handle keeps its mesh): remove and add.
      if (pointed != (edits.meshOf(mCubes[i]) == mLitBox)) {
        edits.removeInstance(mCubes[i]);
        mCubes[i] = edits.addInstance(pointed ? mLitBox : mBox, m, "cube");
        if (pointed) ++mHighlights;
      } else {
        edits.setTransform(mCubes[i], m);
      }
    }
  }

  void shutdown() override {
    std::printf("cave animation: %d cubes, %d highlights\n", CUBES, mHighlights);
  }

private:
  static constexpr int CUBES = 8;

  // Cube i on a 0.6 m circle 1.2 m in front of the CAVE's centre, orbiting at 0.25 turns per
  // second and spinning about its own vertical.
  cavern::Mat4d placement(int i, double t) const {
    const double a = 2.0 * M_PI * (double(i) / CUBES + 0.25 * t);
    const cavern::Vec3d centre(0.6 * std::cos(a), 0.2 + 0.15 * std::sin(3 * a), -0.4 + 0.6 * std::sin(a));
    return glm::translate(cavern::Mat4d(1.0), centre) * glm::rotate(cavern::Mat4d(1.0), 2.0 * a, mUp);
  }

  static cavern::Mat4d poseMatrix(const cavern::Pose& p) {
    return glm::translate(cavern::Mat4d(1.0), p.position) * cavern::Mat4d(glm::mat3_cast(p.orientation));
  }

  int mCubeMaterial = -1, mHighlightMaterial = -1, mBox = -1, mLitBox = -1;
  std::vector<cavern::InstanceHandle> mCubes;
  int mGrabbed = -1;
  cavern::Mat4d mWandFromCube{1.0};
  cavern::Vec3d mUp{0.0, 1.0, 0.0};
  int mHighlights = 0;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    cavern::AppOptions o;
    o.title = "cave animation";
    o.out = "cave_animation_out";
    demo::Choices c;
    c.display = CAVERN_SOURCE_DIR "/display_configs/cave4.json";
    if (!demo::parse(argc, argv, o, c, "usage: demo_cave_animation [options]\n")) return 2;
    demo::start(o, c);
    cavern::Placement place;
    place.roomUp = o.display.up;
    o.scene = c.scene.empty() ? cavern::makeDefaultScene(o.display.up) : cavern::loadGltf(c.scene, place);
    CaveAnimation app;
    return cavern::runApplication(app, std::move(o));
  } catch (const cavern::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
