// Resolution scaling for presentation: a view rendered at fewer pixels stretched back to its wall's pixels.
#pragma once

#include "cavern/raster/RasterTypes.h"

namespace cavern {

// dst = src's colour resized to width x height by nearest neighbour (pixel centres mapped
// proportionally); depth and ids are not carried (presentation shows colour only). Same size:
// an exact copy of the colour.
void upscaleColour(const raster::Target& src, int width, int height, raster::Target& dst);

}  // namespace cavern
