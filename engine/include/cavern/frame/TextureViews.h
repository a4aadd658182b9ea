// The rasterizer's views of a scene's textures: level 0, the mip chain, wrap modes and filter.
#pragma once

#include <vector>

#include "cavern/raster/RasterTypes.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Holds one raster::TextureView per Scene::textures entry (same order) plus the level arrays
// they point into; valid while the scene lives and this object is not moved from.
class TextureViews {
public:
  explicit TextureViews(const Scene& scene);
  TextureViews(const TextureViews&) = delete;
  TextureViews& operator=(const TextureViews&) = delete;

  const std::vector<raster::TextureView>& views() const noexcept { return mViews; }

private:
  std::vector<std::vector<raster::TextureLevel>> mLevels;
  std::vector<raster::TextureView> mViews;
};

}  // namespace cavern
