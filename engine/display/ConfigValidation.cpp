// Wall-corner validation and repair: degenerate, swapped and non-rectangular corners, with residuals.
#include "ConfigValidation.h"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "cavern/base/Error.h"

namespace cavern::config {

namespace {

constexpr double RAD_TO_DEG = 180.0 / std::numbers::pi;

// Angle at lower-left between the two edges, in degrees (atan2: accurate near 0, 90 and 180).
double cornerAngleDeg(const Vec3d& ex, const Vec3d& ey) {
  return std::atan2(glm::length(glm::cross(ex, ey)), glm::dot(ex, ey)) * RAD_TO_DEG;
}

struct Candidate {
  Vec3d ll, lr, ul;
  std::optional<Vec3d> ur;
  const char* advice;
};

// Residuals of a corner set in millimetres (angle error at the far corner, fourth corner).
struct Measured {
  double exLen = 0, eyLen = 0;
  double angleDeg = 90, angleErrorDeg = 0, angleErrorMm = 0;
  std::optional<double> fourthMm;
  double planarityMm = 0;
  Vec3d normal{0, 0, 1};
  double pitchMm = 0;  // the smaller of the two pixel pitches
  // Default tolerance: one pixel at the wall's own pitch, and never more than one pixel at the
  // reference pitch (1920 px across 3 m), the pitch every cavern pixel threshold is stated at.
  double defaultToleranceMm() const noexcept { return std::min(pitchMm, REFERENCE_PITCH_MM); }
};

Measured measure(const Vec3d& ll, const Vec3d& lr, const Vec3d& ul, const std::optional<Vec3d>& ur,
                 int pixelWidth, int pixelHeight) {
  Measured m;
  const Vec3d ex = lr - ll, ey = ul - ll;
  m.exLen = glm::length(ex);
  m.eyLen = glm::length(ey);
  m.angleDeg = cornerAngleDeg(ex, ey);
  m.angleErrorDeg = std::abs(90.0 - m.angleDeg);
  // height * sin(angle error) = |ey| * |cos(angle)| = the component of ey along the lower edge.
  m.angleErrorMm = std::abs(glm::dot(ex, ey)) / m.exLen * 1000.0;
  const Vec3d n = glm::cross(ex, ey);
  m.normal = n / glm::length(n);
  m.pitchMm = std::min(m.exLen / pixelWidth, m.eyLen / pixelHeight) * 1000.0;
  if (ur) {
    const Vec3d predicted = lr + ul - ll;
    m.fourthMm = glm::length(*ur - predicted) * 1000.0;
    m.planarityMm = std::abs(glm::dot(m.normal, *ur - ll)) * 1000.0;
  }
  return m;
}

}  // namespace

CheckedWall checkWallCorners(const WallCorners& c, const WallCheckContext& ctx) {
  const LengthUnit& unit = ctx.unit;
  const std::string u = std::string(unit.name);
  auto fail = [&](const ValueRef& at, const std::string& problem) -> void {
    throw InputError(ctx.file, at.line, at.path, problem);
  };
  auto len = [&](double metres) { return num(unit.fromMetres(metres)) + " " + u; };

  const Vec3d& ll = c.lowerLeft;
  const Vec3d& lr = c.lowerRight;
  const Vec3d& ul = c.upperLeft;
  const Vec3d ex = lr - ll, ey = ul - ll;
  const double exLen = glm::length(ex), eyLen = glm::length(ey);

  // 1. Coincident corners.
  if (!(exLen >= MIN_EDGE_M)) {
    fail(c.fromCentre ? c.wallRef : c.lowerRightRef,
         c.fromCentre ? "the wall has no width: its lower edge is " + len(exLen) + " long (shorter than 1e-9 m); give a positive \"width\""
                      : "lower_left and lower_right coincide: the lower edge is " + len(exLen) +
                            " long (shorter than 1e-9 m); lower_right must be the image's lower-right corner, "
                            "the wall's width to the right of lower_left");
  }
  if (!(eyLen >= MIN_EDGE_M)) {
    fail(c.fromCentre ? c.wallRef : c.upperLeftRef,
         c.fromCentre ? "the wall has no height: its left edge is " + len(eyLen) + " long (shorter than 1e-9 m); give a positive \"height\""
                      : "lower_left and upper_left coincide: the left edge is " + len(eyLen) +
                            " long (shorter than 1e-9 m); upper_left must be the image's upper-left corner, "
                            "the wall's height above lower_left");
  }
  // 2. Collinear corners.
  const double sine = glm::length(glm::cross(ex, ey)) / (exLen * eyLen);
  if (!(sine >= MIN_CORNER_SINE)) {
    fail(c.wallRef, "lower_left, lower_right and upper_left are collinear: the angle at lower_left is " +
                        num(cornerAngleDeg(ex, ey)) + " degrees (sine " + num(sine) +
                        ", below 1e-6), so they span no plane; upper_left must be above lower_left, at a "
                        "right angle to the lower edge (lower_left -> lower_right)");
  }

  Measured m = measure(ll, lr, ul, c.upperRight, ctx.pixelWidth, ctx.pixelHeight);
  const double toleranceMm = ctx.toleranceMm.value_or(m.defaultToleranceMm());
  const std::string toleranceText =
      ctx.toleranceMm ? "the tolerance of " + num(toleranceMm) + " mm (corner_tolerance_mm)"
                      : "the tolerance of " + num(toleranceMm) + " mm (1 pixel at the smaller of the wall's pitch, " +
                            num(m.pitchMm) + " mm, and the reference pitch of 1.5625 mm, 1920 px across 3 m; set "
                            "\"corner_tolerance_mm\" to accept more)";

  // 3. Facing: the normal vr x vu must point towards the viewer, or the wall would be mirrored.
  const double signedDistance = glm::dot(m.normal, ctx.viewerPoint - ll);
  if (!(signedDistance > MIN_EDGE_M)) {
    std::string problem;
    if (std::abs(signedDistance) <= MIN_EDGE_M) {
      problem = "the wall's plane passes through " + ctx.viewerDescription + " (signed distance " +
                len(signedDistance) + "); a wall must be in front of the viewer: move the wall or the default head";
      fail(c.wallRef, problem);
    }
    problem = "the wall faces away from " + ctx.viewerDescription + ": its front side (" +
              std::string(c.fromCentre ? "" : "lower_left -> lower_right x lower_left -> upper_left, ") + "normal " +
              vecInUnit(m.normal, LengthUnit{"m"}) + ") is behind, signed distance " + len(signedDistance) +
              ", so it would be shown mirrored";
    if (c.fromCentre) {
      problem += "; " + c.facingAdvice + ". " + ctx.behindAdvice;
    } else {
      // Try the usual mistakes and name the one that gives a front-facing rectangle.
      const Vec3d impliedUr = c.upperRight.value_or(lr + ul - ll);
      std::vector<Candidate> candidates = {
          {lr, ll, ul, c.upperRight, "lower_left and lower_right look swapped; exchange them"},
          {ul, lr, ll, c.upperRight, "lower_left and upper_left look swapped; exchange them"},
          {ll, ul, lr, c.upperRight, "lower_right and upper_left look swapped; exchange them"},
          {lr, ll, impliedUr, c.upperRight ? std::optional<Vec3d>(ul) : std::nullopt,
           c.upperRight ? "left and right look exchanged (corners named as seen from behind the wall): exchange "
                          "lower_left with lower_right and upper_left with upper_right"
                        : "left and right look exchanged (corners named as seen from behind the wall): exchange "
                          "lower_left with lower_right, and make upper_left the corner above the new lower_left"},
          {ul, impliedUr, ll, c.upperRight ? std::optional<Vec3d>(lr) : std::nullopt,
           c.upperRight ? "top and bottom look exchanged: exchange lower_left with upper_left and lower_right with upper_right"
                        : "top and bottom look exchanged: exchange lower_left with upper_left, and make lower_right "
                          "the corner below the implied upper_right"},
      };
      const Candidate* best = nullptr;
      double bestAspect = 0;
      for (const Candidate& k : candidates) {
        const Vec3d kx = k.lr - k.ll, ky = k.ul - k.ll;
        const double kxl = glm::length(kx), kyl = glm::length(ky);
        if (!(kxl >= MIN_EDGE_M) || !(kyl >= MIN_EDGE_M)) continue;
        if (!(glm::length(glm::cross(kx, ky)) / (kxl * kyl) >= MIN_CORNER_SINE)) continue;
        const Measured km = measure(k.ll, k.lr, k.ul, k.ur, ctx.pixelWidth, ctx.pixelHeight);
        if (!(glm::dot(km.normal, ctx.viewerPoint - k.ll) > MIN_EDGE_M)) continue;
        const double tol = ctx.toleranceMm.value_or(km.defaultToleranceMm());
        if (km.angleErrorMm > tol || (km.fourthMm && *km.fourthMm > tol)) continue;
        // Prefer the exchange that gives the most nearly square pixels (a rotated wall would not).
        const double aspect = std::abs(std::log((kxl / ctx.pixelWidth) / (kyl / ctx.pixelHeight)));
        if (!best || aspect < bestAspect - 1e-9) {
          best = &k;
          bestAspect = aspect;
        }
      }
      if (best) {
        problem += "; " + std::string(best->advice) + ": lower_left " + vecInUnit(best->ll, unit) + ", lower_right " +
                   vecInUnit(best->lr, unit) + ", upper_left " + vecInUnit(best->ul, unit);
        if (best->ur) problem += ", upper_right " + vecInUnit(*best->ur, unit);
        problem += " (" + u + ")";
      } else {
        problem += "; give the corners as seen from the viewer's side: lower_left -> lower_right runs to the "
                   "viewer's right and lower_left -> upper_left runs up the image";
      }
      problem += ". " + ctx.behindAdvice;
    }
    fail(c.wallRef, problem);
  }

  // 4. Rectangle within the tolerance.
  const Vec3d vr = ex / exLen;
  const Vec3d vu = glm::cross(m.normal, vr);
  const Vec3d repairedUl = ll + eyLen * vu;
  const bool angleBad = m.angleErrorMm > toleranceMm;
  const bool fourthBad = m.fourthMm && *m.fourthMm > toleranceMm;
  if (angleBad || fourthBad) {
    std::string fourthText;
    if (m.fourthMm)
      fourthText = "upper_right is " + num(*m.fourthMm) + " mm (" + num(*m.fourthMm / m.pitchMm) +
                   " px) from lower_right + upper_left - lower_left (" + num(*m.fourthMm / REFERENCE_PITCH_MM) +
                   " px at the reference pitch of 1.5625 mm) and " + num(m.planarityMm) +
                   " mm from the plane of the other three corners";
    const std::string angleText = "the angle at lower_left is " + num(m.angleDeg, 9) + " degrees, " +
                                  num(m.angleErrorDeg) + " degrees from 90 = " + num(m.angleErrorMm) +
                                  " mm at the far corner";
    std::string problem;
    if (angleBad) {
      problem = "the corners are not a rectangle: " + angleText + ", more than " + toleranceText;
      if (m.fourthMm) problem += "; " + fourthText;
      const Vec3d rightUr = lr + (repairedUl - ll);
      problem += "; for a rectangle that keeps lower_left, the lower edge and the height, upper_left would be " +
                 vecInUnit(repairedUl, unit) + " and upper_right " + vecInUnit(rightUr, unit) + " (" + u + ")";
      fail(c.fromCentre ? c.wallRef : c.upperLeftRef, problem);
    }
    problem = "upper_right does not complete a rectangle: " + fourthText + ", more than " + toleranceText + " (" +
              angleText + "); for a rectangle upper_right would be " + vecInUnit(lr + ul - ll, unit) + " (" + u + ")";
    fail(c.upperRightRef, problem);
  }

  CheckedWall out;
  out.residuals.cornerAngleErrorDeg = m.angleErrorDeg;
  out.residuals.cornerAngleErrorMm = m.angleErrorMm;
  out.residuals.fourthCornerMm = m.fourthMm;
  if (m.fourthMm) out.residuals.fourthCornerPx = *m.fourthMm / m.pitchMm;
  out.residuals.planarityMm = m.planarityMm;

  // 5. Repair: orthonormalize, keeping lower_left, the lower edge's direction and the height.
  Vec3d useUl = ul;
  const double cosine = std::abs(glm::dot(ex, ey)) / (exLen * eyLen);
  if (cosine > REPAIR_MIN_COSINE) {
    useUl = repairedUl;
    out.residuals.repair = "orthonormalized: upper_left moved by " + num(glm::length(repairedUl - ul) * 1000.0) +
                           " mm so the corner at lower_left is a right angle (it was " + num(m.angleDeg, 9) +
                           " degrees, error " + num(m.angleErrorDeg) + " degrees = " + num(m.angleErrorMm) +
                           " mm at the far corner, within " + num(toleranceMm) +
                           " mm); lower_left, the lower edge and the height kept";
  }
  std::optional<Screen> s = Screen::fromCorners(ll, lr, useUl);
  if (!s || !(std::abs(glm::dot(s->right, s->up)) <= 1e-9))
    fail(c.wallRef, "the corners do not give a usable screen (internal check); check the corner values");
  out.screen = *s;

  std::string note;
  if (!out.residuals.repair.empty()) note = out.residuals.repair;
  if (m.fourthMm && *m.fourthMm > 1e-6) {
    if (!note.empty()) note += "; ";
    note += "upper_right residual " + num(*m.fourthMm) + " mm (" + num(*out.residuals.fourthCornerPx) +
            " px), planarity " + num(m.planarityMm) + " mm, accepted (within " + num(toleranceMm) + " mm)";
  }
  if (!note.empty()) note = "wall \"" + ctx.wallName + "\" (" + ctx.file + ":" + std::to_string(c.wallRef.line) + "): " + note;
  out.note = note;
  return out;
}

namespace {

// sin and cos of an angle in degrees, exact at multiples of 90.
void sinCosDeg(double deg, double& s, double& c) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  if (r == 0.0) { s = 0; c = 1; return; }
  if (r == 90.0) { s = 1; c = 0; return; }
  if (r == 180.0) { s = 0; c = -1; return; }
  if (r == 270.0) { s = -1; c = 0; return; }
  const double a = r * (std::numbers::pi / 180.0);
  s = std::sin(a);
  c = std::cos(a);
}

// Rodrigues: v rotated right-handedly about the unit axis a by the angle with sine s, cosine c.
Vec3d rotate(const Vec3d& a, double s, double c, const Vec3d& v) {
  return c * v + s * glm::cross(a, v) + ((1.0 - c) * glm::dot(a, v)) * a;
}

}  // namespace

WallBasis basisFromAngles(UpAxis up, double headingDeg, double pitchDeg, double rollDeg) noexcept {
  const Vec3d vu0 = upVector(up);
  const Vec3d vr0 = (up == UpAxis::PosX || up == UpAxis::NegX) ? Vec3d(0, 1, 0) : Vec3d(1, 0, 0);
  const Vec3d vn0 = glm::cross(vr0, vu0);
  double sh, ch, sp, cp, sr, cr;
  sinCosDeg(headingDeg, sh, ch);
  sinCosDeg(pitchDeg, sp, cp);
  sinCosDeg(rollDeg, sr, cr);
  // R v = Rh (Rp (Rr v)), each about a fixed reference axis: the same as heading first, then
  // pitch about the turned right axis, then roll about the resulting normal (intrinsic).
  auto apply = [&](const Vec3d& v) { return rotate(vu0, sh, ch, rotate(vr0, sp, cp, rotate(vn0, sr, cr, v))); };
  return WallBasis{apply(vr0), apply(vu0), apply(vn0)};
}

}  // namespace cavern::config
