// Measures a display's geometry for `cavern check-display`: wall sizes and pitches, which walls meet, the angle and seam gap between them, and how flat tiled groups are.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Screen.h"

namespace cavern {

// Conventions (all of them are measured on the screens' rectangles: lower-left, lower-right,
// upper-left and the implied upper-right = lower-right + upper-left - lower-left):
//
// * Interior angle: the dihedral angle between two walls that meet at an edge, measured through
//   the side the walls face (the side their normals point into, where the viewer stands).
//   In the plane across the shared edge, let a and b be the unit directions from the edge into
//   wall A and into wall B. theta = angle(a, b) in [0, 180]. The interior angle is theta when B
//   leans towards A's viewing side (nA . b >= 0, a concave corner: a CAVE), and 360 - theta when
//   it leans away (a convex corner: walls seen from outside). So a CAVE wall-wall or wall-floor
//   corner is 90, a flat tiling 180, a concave curved wall of segments at 20 degree steps 160,
//   and the outside of a cube 270. For two walls that touch only at a corner the interior angle
//   is 180 minus the angle between their normals (90 for perpendicular walls, 180 for parallel).
// * Seam gap (millimetres, signed): positive is a gap, negative an overlap.
//   - Coplanar walls (normals within coplanarToleranceDeg, the second's corners within the
//     adjacency tolerance of the first's plane, edges parallel): both rectangles are expressed in
//     the first wall's (right, up) coordinates; along the axis across the seam the gap is the
//     distance between the facing edges, negative when the intervals overlap (the rectangles'
//     projections onto each other's plane intersect). Two tiles 3 mm apart: +3; 5 mm over: -5.
//   - Angled walls: in the plane across the shared edge, the two walls' lines meet at the ideal
//     corner X. tA and tB are how far each wall's edge stops short of X (negative: it runs past X,
//     behind the other wall). If either is negative the seam is an overlap of min(tA, tB);
//     otherwise the gap is the distance between the two edges (a CAVE with its left wall 12 mm
//     outward: +12 mm).
//   - Corner contacts: the distance between the nearest corners. Coplanar rectangles that share
//     less than the tolerance of edge are corner contacts too: their gap is the distance between
//     the nearest corners when they are apart on both axes, else the larger of the two axis
//     separations (negative: the corners overlap).
// * Adjacency: two walls fixed to the same frame (both room or both head) are adjacent when an
//   edge of one lies within the tolerance of a roughly parallel edge of the other (the edges
//   sharing more than the tolerance, or half the shorter edge, of length), when coplanar
//   rectangles intersect or come within the tolerance, or when a corner of one lies within the
//   tolerance of a corner of the other. Each adjacent pair is reported once, by its best seam.

// Default tolerance for "within reach" (metres): edges this close count as a seam.
inline constexpr double ADJACENCY_TOLERANCE_M = 0.05;
// Normals closer than this (degrees) make two walls coplanar candidates (tiles).
inline constexpr double COPLANAR_TOLERANCE_DEG = 1.0;
// Edges whose directions differ by more than this (degrees) are not one seam.
inline constexpr double EDGE_PARALLEL_TOLERANCE_DEG = 10.0;

struct AnalysisOptions {
  double adjacencyToleranceM = ADJACENCY_TOLERANCE_M;   // metres
  double coplanarToleranceDeg = COPLANAR_TOLERANCE_DEG; // degrees
};

// A wall's image edges: left = lower-left..upper-left, right = lower-right..upper-right,
// bottom = lower-left..lower-right, top = upper-left..upper-right.
enum class WallEdge { Left, Right, Bottom, Top };
std::string_view wallEdgeName(WallEdge e) noexcept;

enum class ContactKind {
  Edge,    // the walls meet along an edge (a seam)
  Corner,  // they only come together at a corner
};

// One wall as measured.
struct WallReport {
  double widthM = 0;      // metres along the screen's right
  double heightM = 0;     // metres along its up
  double pitchXMm = 0;    // millimetres per pixel across; 0 when the wall has no resolution
  double pitchYMm = 0;    // millimetres per pixel up; 0 when the wall has no resolution
  double areaM2 = 0;      // square metres
  Vec3d centre{0.0};      // metres, in the frame the wall is fixed to (room, or head)
  Vec3d normal{0, 0, 1};  // unit, towards the viewer, same frame
  bool headAttached = false;
};

// Two walls that come together.
struct WallPairReport {
  std::size_t first = 0, second = 0;   // wall indices in file order, first < second
  ContactKind kind = ContactKind::Edge;
  WallEdge firstEdge = WallEdge::Left;   // the edge of `first` at the seam (Edge only)
  WallEdge secondEdge = WallEdge::Left;  // the edge of `second` at the seam (Edge only)
  double interiorAngleDeg = 180;       // see the conventions above
  double gapMm = 0;                    // > 0 gap, < 0 overlap
  double seamLengthM = 0;              // length the two edges share (Edge), 0 for Corner
  double stepMm = 0;                   // coplanar pairs: second's centre off first's plane, mm (signed along first's normal)
  bool coplanar = false;               // |interior angle - 180| <= coplanarToleranceDeg
  bool facingConsistent = true;        // false when one wall faces the opposite way of the other
};

// A group of walls joined by coplanar seams (a tiled wall) and how flat it is.
struct CoplanarGroup {
  std::vector<std::size_t> walls;  // wall indices, ascending
  double planarityMm = 0;          // largest corner distance from the group's plane, mm
  double normalSpreadDeg = 0;      // largest angle between a wall's normal and the group's normal
};

struct DisplayAnalysis {
  std::vector<WallReport> walls;        // in file order
  std::vector<WallPairReport> pairs;    // by (first, second)
  std::vector<CoplanarGroup> coplanarGroups;  // groups of two or more walls
};

// Measures one wall.
WallReport analyzeWall(const WallConfig& wall) noexcept;

// How two screens (in the same frame) come together, or nothing when they are not adjacent.
// firstIndex/secondIndex are copied into the result.
std::optional<WallPairReport> analyzeWallPair(const Screen& a, const Screen& b, const AnalysisOptions& opts = {},
                                              std::size_t firstIndex = 0, std::size_t secondIndex = 1);

// Measures every wall, every adjacent pair and every coplanar group of a display.
// The group's plane: through the centroid of its walls' corners with the normalized mean normal.
DisplayAnalysis analyzeDisplay(const DisplayConfig& config, const AnalysisOptions& opts = {});

}  // namespace cavern
