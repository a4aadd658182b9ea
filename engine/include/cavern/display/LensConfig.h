// A head-attached wall's lens: the distortion pre-warp and chromatic aberration its image needs.
//
// THE "lens" SECTION of a wall (HMD-style displays; optional, meant for "attached_to": "head"):
//
//   "lens": {
//     "model": "openhmd_poly",          required: the radial model (the only one so far, below)
//     "coefficients": [a, b, c, d],     required: four numbers, d > 0 (the model's slope at the
//                                       lens centre; d <= 0 has no invertible range)
//     "warp_scale": 0.03175,            required, a length > 0: the normalisation radius, the
//                                       panel distance from the lens centre that is r = 1
//     "center": [x, y],                 required, lengths: the lens centre on the panel, measured
//                                       from the wall's lower-left corner along its right and up
//                                       edges (OpenHMD's LensCenter, metres from the bottom-left
//                                       of the eye's viewport)
//     "chromatic": [r, g, b],           optional, default [1, 1, 1]: per-channel scale of the
//                                       looked-up radius (OpenHMD's "aberr"), each in [0.5, 2]
//     "eye": "left"                     required: the eye that looks through this lens ("left"
//                                       or "right"): the view of the wall the pre-warp applies to
//   }
//
// Lengths are in the file's "units", converted to metres at load.
//
// THE MODEL "openhmd_poly" (OpenHMD's universal distortion, src/shaders.c distortion_frag, with the
// coefficients of ohmd_set_universal_distortion_k): for a panel point p (metres on the wall),
//   r = |p - center| / warp_scale                                (normalised panel radius)
//   f(r) = r (a r^3 + b r^2 + c r + d)                           (lookup radius, green channel)
//   the panel shows the rendered (undistorted) image at   center + chromatic[k] f(r) warp_scale (p - center) / |p - center|
// for channel k: the polynomial runs in the LOOKUP direction, panel -> rendered image. The rendered
// image is the wall's own off-axis view (same rectangle, same pixels), as in OpenHMD where the eye
// texture spans the viewport. engine/include/cavern/present/LensDistortion.h applies it.
//
// REAL NUMBERS (display_configs/hmd_dk2.json): Oculus Rift DK2. Panel: the DK2 Specification
// rev 0.4 (Oculus VR, 30 May 2014; github.com/facebookarchive/RiftDK2, Documentation/
// DK2Specification.tex): 1920 x 1080 viewed landscape (960 x 1080 per eye), viewable area
// 125.76 mm x 70.74 mm, lens centres 63.5 mm apart, 75 Hz. Lens: OpenHMD's Rift driver
// (github.com/OpenHMD/OpenHMD, src/drv_oculus_rift/rift.c, "hand-calibration" for REV_DK2):
// coefficients [0.247, -0.145, 0.103, 0.795], chromatic [0.985, 1.000, 1.015]; warp_scale as
// OpenHMD's examples/opengl/main.c derives it (the larger horizontal distance from the lens
// centre to its viewport's edges: lens_sep / 2 = 31.75 mm).
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "cavern/display/ConfigSection.h"
#include "cavern/display/Eye.h"
#include "cavern/math/Types.h"

namespace cavern {

// The closed set of radial lens models.
enum class LensModel { OpenHmdPoly };

// The model's config name ("openhmd_poly").
std::string_view lensModelName(LensModel m) noexcept;

struct LensConfig {
  bool given = false;                            // the wall had a "lens" section
  LensModel model = LensModel::OpenHmdPoly;
  std::array<double, 4> coefficients{0, 0, 0, 1};  // a, b, c, d (dimensionless; identity default)
  double warpScale = 1.0;                        // metres on the panel per unit normalised radius
  Vec2d centre{0.0};                             // metres from the wall's lower-left, along right, up
  std::array<double, 3> chromatic{1, 1, 1};      // scale of the lookup radius for R, G, B
  Eye eye = Eye::Left;                           // the eye that looks through the lens
  int line = 0;                                  // where the section starts, for messages
  std::string path;                              // its JSON pointer ("/walls/0/lens")
};

// Reads a wall's "lens" section; throws InputError naming file, line and field on any error.
LensConfig readLensSection(const JsonValue& section, const ConfigSectionContext& where);

}  // namespace cavern
