// Arbitrary output variables derived from a rendered view: Euclidean eye distance.
#pragma once

#include <vector>

#include "cavern/display/ViewSpec.h"
#include "cavern/raster/RasterTypes.h"

namespace cavern {

// Euclidean distance in metres from the eye to the surface seen at each pixel centre, from the
// reversed-Z depth (w = n / depth) and the pixel's ray through the off-axis frustum (double);
// +inf where nothing was drawn.
std::vector<float> eyeDistanceAov(const ViewSpec& view, const raster::Target& target);

}  // namespace cavern
