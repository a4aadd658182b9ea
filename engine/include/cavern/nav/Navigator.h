// Navigation modes (fly, walk with gravity, orbit) that turn device input into motion of the scene.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "cavern/nav/NavigationTransform.h"

namespace cavern {

enum class NavigationMode { Fly, Walk, Orbit };
std::string navigationModeName(NavigationMode m);                    // "fly", "walk", "orbit"
std::optional<NavigationMode> parseNavigationMode(const std::string& s);

// What the user asks for this frame, device independent; each rate in [-1, 1] (clamped).
// The devices map onto it (see cavern/nav/NavigationInput.h): keyboard W/S, A/D, Q/E and the
// mouse; the SpaceMouse's six axes; the DTrack flystick's joystick and buttons.
struct NavigationInput {
  Vec3d travel{0.0};     // x right, y up, z backwards, in the steering frame (head, or wand)
  double turn = 0.0;     // + turns the user left (the scene right) about the up axis
  double pitch = 0.0;    // orbit: tilt is not allowed (the world stays level); unused elsewhere
  double zoom = 0.0;     // + grows the scene about the pivot (the user shrinks)
  bool fast = false;     // 4x speed
  bool steerByWand = false;  // travel along the wand's axes instead of the head's
  Pose roomFromWand;     // the wand pose when steerByWand
};

struct NavigatorOptions {
  double speed = 1.5;                  // m/s at full travel (room metres, whatever the scale)
  double turnRate = 1.0471975511965976;  // rad/s at full turn (60 degrees per second)
  double zoomRate = 0.6931471805599453;  // full zoom doubles or halves the scale per second
  double gravity = 9.81;               // walk: m/s^2 while falling
  double stepHeight = 0.4;             // walk: ground up to this far above the feet is stepped onto
  double floorHeight = 0.0;            // walk: the room floor's height along up (metres)
  Vec3d orbitCentreScene{0.0};         // orbit: the scene point turned and zoomed about
};

// Walk mode asks the scene where its ground is: the distance (scene units) along the unit
// direction `dirScene` from `fromScene` to the first surface, or nothing when it hits none (the
// scene picker provides it; tests give planes).
using GroundQuery = std::function<std::optional<double>(const Vec3d& fromScene, const Vec3d& dirScene)>;

class Navigator {
public:
  explicit Navigator(NavigationTransform start = {}, NavigatorOptions options = {});

  // Advances by dt seconds with the head at roomFromHead. Deterministic: the same inputs and dt
  // give the same transform, bit for bit. Non-finite input is ignored (the transform never
  // becomes NaN).
  void update(double dt, const NavigationInput& input, const Pose& roomFromHead, const GroundQuery& ground = {});

  const NavigationTransform& transform() const noexcept { return mTransform; }
  void setTransform(const NavigationTransform& t) noexcept { mTransform = t; }
  NavigationMode mode() const noexcept { return mMode; }
  void setMode(NavigationMode m) noexcept;
  const NavigatorOptions& options() const noexcept { return mOptions; }
  double fallSpeed() const noexcept { return mFallSpeed; }  // walk: current fall speed, m/s

private:
  NavigationTransform mTransform;
  NavigatorOptions mOptions;
  NavigationMode mMode = NavigationMode::Fly;
  double mFallSpeed = 0.0;
};

}  // namespace cavern
