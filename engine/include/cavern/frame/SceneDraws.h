// Turns a Scene into per-view rasterizer draws: double-precision placement, eye subtracted first.
#pragma once

#include <vector>

#include "cavern/display/ViewSpec.h"
#include "cavern/frame/TextureViews.h"
#include "cavern/raster/RasterTypes.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Holds the rasterizer's views of a scene's textures and materials (built once per scene) and
// fills the per-view draw list (eyeFromModel = eyeFromRoom * roomFromModel in double, rounded
// to float once: the "eye-relative float with double set-up" path).
class SceneDraws {
public:
  explicit SceneDraws(const Scene& scene);

  // Draws for one view; `out` is reused between calls.
  void build(const ViewSpec& view, std::vector<raster::DrawItem>& out) const;
  // The scene's lights in the view's eye frame.
  raster::Lights lights(const ViewSpec& view) const;
  const Scene& scene() const noexcept { return *mScene; }

private:
  const Scene* mScene;
  TextureViews mTextures;
  std::vector<raster::Material> mMaterials;  // one per scene material, plus a default at the end
};

// The rasterizer's view for a ViewSpec at a pixel size.
raster::View rasterView(const ViewSpec& view, int width, int height, const raster::Lights& lights,
                        const Vec4f& clearColour);

}  // namespace cavern
