// The rasterizer's views of a scene's textures: level 0, the mip chain, wrap modes and filter.
#pragma once

#include <vector>

#include "cavern/raster/RasterTypes.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Holds one raster::TextureView per Scene::textures entry (same order) plus the level arrays
// they point into; valid while the scene lives and this object is not moved from.
// Each view: level 0 = Texture::texels; levels[0..levelCount) = level 0 then Texture::mips (when
// the scene has none, or they do not form the chain mipSize() describes, the chain is built here
// and kept in this object); wrapS / wrapT from the texture's wraps (a wrap left at Repeat with
// its legacy repeat flag false counts as ClampToEdge) and repeatS / repeatT set to match, so the
// sampler's legacy rule never changes them; filter from Texture::filter. A texture whose texels
// do not match its size gets a view with no texels (not usable: drawn untextured).
class TextureViews {
public:
  explicit TextureViews(const Scene& scene);
  TextureViews(const TextureViews&) = delete;
  TextureViews& operator=(const TextureViews&) = delete;

  const std::vector<raster::TextureView>& views() const noexcept { return mViews; }

private:
  std::vector<std::vector<raster::TextureLevel>> mLevels;  // per texture: level 0, 1, ...
  std::vector<std::vector<Texture::Level>> mBuilt;         // chains built here (see above)
  std::vector<raster::TextureView> mViews;
};

}  // namespace cavern
