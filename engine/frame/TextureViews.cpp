// Builds the rasterizer's texture views (levels, wrap, filter) from a scene's decoded textures.
#include "cavern/frame/TextureViews.h"

namespace cavern {

TextureViews::TextureViews(const Scene& scene) {
  mLevels.resize(scene.textures.size());
  mViews.reserve(scene.textures.size());
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    raster::TextureView v;
    v.texels = t.texels.data();
    v.width = t.width;
    v.height = t.height;
    v.wrapS = t.repeatS ? raster::WrapMode::Repeat : raster::WrapMode::ClampToEdge;
    v.wrapT = t.repeatT ? raster::WrapMode::Repeat : raster::WrapMode::ClampToEdge;
    v.repeatS = t.repeatS;
    v.repeatT = t.repeatT;
    mLevels[i].push_back(raster::TextureLevel{t.texels.data(), t.width, t.height});
    v.levels = mLevels[i].data();
    v.levelCount = 1;
    mViews.push_back(v);
  }
}

}  // namespace cavern
