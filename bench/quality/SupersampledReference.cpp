// Supersampled references: tiles of a finer image, or sub-pixel shifts, averaged in linear light.
#include "SupersampledReference.h"

#include <stdexcept>

namespace cavern::bench {

void renderAdjusted(raster::Rasterizer& rasterizer, const BenchView& view, const Mat4d& ndcAdjust, int samples,
                    raster::TextureFilter filter, raster::Target& target, std::vector<raster::DrawItem>& draws,
                    raster::Stats* stats) {
  ViewSpec spec = view.spec;
  spec.clipFromEye = ndcAdjust * spec.clipFromEye;
  view.scene->build(spec, draws);
  raster::View v = rasterView(spec, view.width, view.height, view.scene->lights(spec), view.scene->scene().background);
  v.samples = samples;
  v.filterOverride = filter;
  v.writeDepth = false;
  v.writeIds = false;
  rasterizer.render(v, draws, target, stats);
}

LinearImage renderTiledReference(raster::Rasterizer& rasterizer, const BenchView& view, int grid,
                                 raster::TextureFilter filter) {
  if (grid < 1) throw std::runtime_error("renderTiledReference: grid must be >= 1");
  const int w = view.width, h = view.height;
  LinearImage sum;
  sum.width = w;
  sum.height = h;
  sum.rgb.assign(static_cast<size_t>(w) * h * 3, 0.0);
  raster::Target tile;
  std::vector<raster::DrawItem> draws;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      // Tile (i, j), column i from the left, row j from the top, has its centre at NDC (cx, cy);
      // x' = grid (x - cx w) maps the tile's NDC range onto [-1, 1] (y likewise).
      const double cx = -1.0 + (2.0 * i + 1.0) / grid, cy = 1.0 - (2.0 * j + 1.0) / grid;
      Mat4d zoom(1.0);
      zoom[0][0] = grid;
      zoom[1][1] = grid;
      zoom[3][0] = -grid * cx;
      zoom[3][1] = -grid * cy;
      renderAdjusted(rasterizer, view, zoom, 16, filter, tile, draws);
      const LinearImage lin = decodeTarget(tile);
      // Tile pixel (px, py) is pixel (i w + px, j h + py) of the fine image, which lies in
      // pixel ((i w + px) / grid, (j h + py) / grid) of the view.
      for (int py = 0; py < h; ++py) {
        const int y = (j * h + py) / grid;
        for (int px = 0; px < w; ++px) {
          const int x = (i * w + px) / grid;
          for (int c = 0; c < 3; ++c)
            sum.rgb[(static_cast<size_t>(y) * w + x) * 3 + c] += lin.rgb[(static_cast<size_t>(py) * w + px) * 3 + c];
        }
      }
    }
  const double scale = 1.0 / (static_cast<double>(grid) * grid);
  for (double& v : sum.rgb) v *= scale;
  return sum;
}

LinearImage renderShiftedReference(raster::Rasterizer& rasterizer, const BenchView& view, int grid,
                                   raster::TextureFilter filter) {
  if (grid < 1) throw std::runtime_error("renderShiftedReference: grid must be >= 1");
  const int w = view.width, h = view.height;
  LinearImage sum;
  sum.width = w;
  sum.height = h;
  sum.rgb.assign(static_cast<size_t>(w) * h * 3, 0.0);
  raster::Target img;
  std::vector<raster::DrawItem> draws;
  for (int b = 0; b < grid; ++b)
    for (int a = 0; a < grid; ++a) {
      const double dx = (a + 0.5) / grid - 0.5, dy = (b + 0.5) / grid - 0.5;  // pixels, y down
      Mat4d shift(1.0);
      shift[3][0] = 2.0 * dx / w;
      shift[3][1] = -2.0 * dy / h;
      renderAdjusted(rasterizer, view, shift, 16, filter, img, draws);
      const LinearImage lin = decodeTarget(img);
      for (size_t k = 0; k < sum.rgb.size(); ++k) sum.rgb[k] += lin.rgb[k];
    }
  const double scale = 1.0 / (static_cast<double>(grid) * grid);
  for (double& v : sum.rgb) v *= scale;
  return sum;
}

}  // namespace cavern::bench
