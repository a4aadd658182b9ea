// Builds the rasterizer's texture views (levels, wrap, filter) from a scene's decoded textures.
#include "cavern/frame/TextureViews.h"

#include "cavern/scene/Mipmap.h"

namespace cavern {

namespace {

raster::WrapMode wrapOf(Texture::Wrap wrap, bool legacyRepeat) {
  switch (wrap) {
    case Texture::Wrap::Repeat:
      return legacyRepeat ? raster::WrapMode::Repeat : raster::WrapMode::ClampToEdge;
    case Texture::Wrap::ClampToEdge:
      return raster::WrapMode::ClampToEdge;
    case Texture::Wrap::MirroredRepeat:
      return raster::WrapMode::MirroredRepeat;
  }
  return raster::WrapMode::Repeat;
}

raster::TextureFilter filterOf(Texture::Filter filter) {
  switch (filter) {
    case Texture::Filter::Nearest:
      return raster::TextureFilter::Nearest;
    case Texture::Filter::Bilinear:
      return raster::TextureFilter::Bilinear;
    case Texture::Filter::Trilinear:
      return raster::TextureFilter::Trilinear;
  }
  return raster::TextureFilter::Trilinear;
}

bool sized(const std::vector<float>& texels, int width, int height) {
  return width > 0 && height > 0 && texels.size() == size_t(width) * size_t(height) * 4;
}

// True when mips are levels 1..n of a width x height image, each of the size mipSize() gives.
bool isChain(const std::vector<Texture::Level>& mips, int width, int height) {
  if (mips.size() + 1 != size_t(mipLevelCount(width, height))) return false;
  for (size_t k = 0; k < mips.size(); ++k) {
    const int w = mipSize(width, int(k) + 1), h = mipSize(height, int(k) + 1);
    if (mips[k].width != w || mips[k].height != h || !sized(mips[k].texels, w, h)) return false;
  }
  return true;
}

}  // namespace

TextureViews::TextureViews(const Scene& scene) {
  const size_t n = scene.textures.size();
  mLevels.resize(n);
  mBuilt.resize(n);
  mViews.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const Texture& t = scene.textures[i];
    raster::TextureView v;
    v.wrapS = wrapOf(t.wrapS, t.repeatS);
    v.wrapT = wrapOf(t.wrapT, t.repeatT);
    v.repeatS = v.wrapS != raster::WrapMode::ClampToEdge;
    v.repeatT = v.wrapT != raster::WrapMode::ClampToEdge;
    v.filter = filterOf(t.filter);
    if (sized(t.texels, t.width, t.height)) {
      v.texels = t.texels.data();
      v.width = t.width;
      v.height = t.height;
      const std::vector<Texture::Level>* mips = &t.mips;
      if (!isChain(t.mips, t.width, t.height)) {
        mBuilt[i] = buildMipChain(t.texels.data(), t.width, t.height);
        mips = &mBuilt[i];
      }
      std::vector<raster::TextureLevel>& levels = mLevels[i];
      levels.reserve(mips->size() + 1);
      levels.push_back(raster::TextureLevel{t.texels.data(), t.width, t.height});
      for (const Texture::Level& l : *mips) levels.push_back(raster::TextureLevel{l.texels.data(), l.width, l.height});
      v.levels = levels.data();
      v.levelCount = int(levels.size());
    }
    mViews.push_back(v);
  }
}

}  // namespace cavern
