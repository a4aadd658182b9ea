// Writes cavern display JSON for measured (possibly wrong) corners and reads numbers back out of
// the reader's messages, for the calibration and adversarial-input checks.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cavern/display/DisplayConfig.h"

namespace cavern::accuracy {

// One wall as a site would measure it (metres, room frame).
struct MeasuredWall {
  std::string name = "wall";
  int pixelsX = 1920, pixelsY = 1440;
  Vec3d lowerLeft{0.0}, lowerRight{0.0}, upperLeft{0.0};
  std::optional<Vec3d> upperRight;
};

// A cavern_display version 1 text in metres with these walls, the default head at `head`
// (identity orientation) and an optional corner_tolerance_mm. Numbers with 17 digits.
std::string displayJson(const std::vector<MeasuredWall>& walls, const Vec3d& head,
                        std::optional<double> cornerToleranceMm = std::nullopt);

// The rectangle w x h metres centred at `centre` with right and up axes (unit, orthogonal).
MeasuredWall rectangleWall(const Vec3d& centre, const Vec3d& right, const Vec3d& up, double w, double h, int pixelsX,
                           int pixelsY);

// The two numbers of "<prefix><a> mm (<b> px)" in `text`; empty when not found.
struct MmPx {
  double mm = 0;
  double px = 0;
};
std::optional<MmPx> findMmPx(const std::string& text, const std::string& prefix);
// The number right before `suffix` (e.g. " mm from the plane"); empty when not found.
std::optional<double> numberBefore(const std::string& text, const std::string& suffix);

}  // namespace cavern::accuracy
