// Measures walls, the seams between adjacent walls (interior angle, signed gap) and the flatness of tiled groups.
#include "cavern/display/DisplayAnalysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace cavern {

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double DEG_PER_RAD = 180.0 / PI;
constexpr double MM_PER_M = 1000.0;
// Cross-section directions within this sine of each other count as a flat (180 degree) seam,
// where the ideal corner is ill-conditioned.
const double FLAT_SINE = std::sin(0.5 / DEG_PER_RAD);
// Sines below this are "the wall does not lean either way" when deciding concave or convex.
constexpr double LEAN_EPS = 1e-9;

// One edge of a rectangle: from p0 to p1, with the unit direction into the rectangle.
struct EdgeSeg {
  Vec3d p0{0.0}, p1{0.0};
  Vec3d inward{0.0};
};

struct Rect {
  Vec3d ll{0.0}, lr{0.0}, ul{0.0}, ur{0.0};
  Vec3d right{1, 0, 0}, up{0, 1, 0}, normal{0, 0, 1};
  double width = 0, height = 0;
  bool valid = false;

  explicit Rect(const Screen& s)
      : ll(s.lowerLeft), lr(s.lowerRight), ul(s.upperLeft), ur(s.upperRight()), right(s.right), up(s.up),
        normal(s.normal), width(s.width), height(s.height) {
    valid = width > 0 && height > 0 && std::isfinite(width) && std::isfinite(height) && isFinite(ll) &&
            isFinite(lr) && isFinite(ul) && isFinite(normal);
  }
  std::array<Vec3d, 4> corners() const { return {ll, lr, ur, ul}; }
  Vec3d centre() const { return 0.25 * (ll + lr + ul + ur); }
  EdgeSeg edge(WallEdge e) const {
    switch (e) {
      case WallEdge::Left: return {ll, ul, right};
      case WallEdge::Right: return {lr, ur, -right};
      case WallEdge::Bottom: return {ll, lr, up};
      case WallEdge::Top: return {ul, ur, -up};
    }
    return {ll, ul, right};
  }
};

constexpr std::array<WallEdge, 4> EDGES = {WallEdge::Left, WallEdge::Right, WallEdge::Bottom, WallEdge::Top};

double clampUnit(double c) { return std::clamp(c, -1.0, 1.0); }

double angleBetweenDeg(const Vec3d& a, const Vec3d& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0) || !(lb > 0)) return 0;
  return std::acos(clampUnit(glm::dot(a, b) / (la * lb))) * DEG_PER_RAD;
}

Vec3d withoutComponent(const Vec3d& v, const Vec3d& unitAxis) { return v - glm::dot(v, unitAxis) * unitAxis; }

Vec3d normalizedOr(const Vec3d& v, const Vec3d& fallback) {
  const double l = glm::length(v);
  return l > 0 && std::isfinite(l) ? v / l : fallback;
}

struct Interior {
  double angleDeg = 180;
  bool facingConsistent = true;
};

// The interior angle between walls A and B meeting at an edge, from the unit directions a and b
// into each wall across the edge (both perpendicular to the edge) and the walls' normals.
Interior interiorAngle(const Vec3d& a, const Vec3d& b, const Vec3d& nA, const Vec3d& nB) {
  const double theta = std::acos(clampUnit(glm::dot(a, b))) * DEG_PER_RAD;
  const double leanA = glm::dot(nA, b);  // > 0: B rises towards A's viewing side
  const double leanB = glm::dot(nB, a);
  Interior r;
  if (std::abs(leanA) <= LEAN_EPS && std::abs(leanB) <= LEAN_EPS) {
    r.angleDeg = theta;
    r.facingConsistent = glm::dot(nA, nB) > 0;
    return r;
  }
  const double lean = std::abs(leanA) >= std::abs(leanB) ? leanA : leanB;
  r.angleDeg = lean >= 0 ? theta : 360.0 - theta;
  r.facingConsistent = !((leanA > LEAN_EPS && leanB < -LEAN_EPS) || (leanA < -LEAN_EPS && leanB > LEAN_EPS));
  return r;
}

// The edge of B that faces back against direction w (B lying on the +w side of A): the edge whose
// inward direction points most along w.
WallEdge edgeFacing(const Rect& b, const Vec3d& w) {
  WallEdge best = WallEdge::Left;
  double bestDot = -2;
  for (WallEdge e : EDGES) {
    const double d = glm::dot(b.edge(e).inward, w);
    if (d > bestDot) {
      bestDot = d;
      best = e;
    }
  }
  return best;
}

double minCornerDistance(const Rect& a, const Rect& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3d& p : a.corners())
    for (const Vec3d& q : b.corners()) best = std::min(best, glm::length(p - q));
  return best;
}

// Coplanar, edge-aligned walls: interval arithmetic in A's (right, up) coordinates.
std::optional<WallPairReport> coplanarPair(const Rect& a, const Rect& b, const AnalysisOptions& opts) {
  const double tol = opts.adjacencyToleranceM;
  double bx0 = std::numeric_limits<double>::infinity(), bx1 = -bx0, by0 = bx0, by1 = -bx0;
  for (const Vec3d& q : b.corners()) {
    const Vec3d d = q - a.ll;
    bx0 = std::min(bx0, glm::dot(d, a.right));
    bx1 = std::max(bx1, glm::dot(d, a.right));
    by0 = std::min(by0, glm::dot(d, a.up));
    by1 = std::max(by1, glm::dot(d, a.up));
  }
  const double ax1 = glm::dot(a.lr - a.ll, a.right), ay1 = glm::dot(a.ul - a.ll, a.up);
  const double gxRight = bx0 - ax1, gxLeft = 0.0 - bx1;  // B right of A / B left of A
  const double gyTop = by0 - ay1, gyBottom = 0.0 - by1;  // B above A / B below A
  const double gx = std::max(gxRight, gxLeft), gy = std::max(gyTop, gyBottom);

  WallPairReport r;
  r.coplanar = true;
  r.stepMm = glm::dot(b.centre() - a.centre(), a.normal) * MM_PER_M;
  // The seam runs across the axis with the larger separation; "along" < 0 is the shared length.
  const bool acrossX = gx >= gy;
  const double across = acrossX ? gx : gy, along = acrossX ? gy : gx;
  const double minStretch =
      std::min(tol, 0.5 * std::min(acrossX ? ay1 : ax1, acrossX ? by1 - by0 : bx1 - bx0));
  if (along < -minStretch) {
    if (across > tol) return std::nullopt;
    r.kind = ContactKind::Edge;
    r.gapMm = across * MM_PER_M;
    r.seamLengthM = -along;
    // The side B is on.
    Vec3d outA;
    if (acrossX) {
      outA = gxRight >= gxLeft ? a.right : -a.right;
      r.firstEdge = gxRight >= gxLeft ? WallEdge::Right : WallEdge::Left;
    } else {
      outA = gyTop >= gyBottom ? a.up : -a.up;
      r.firstEdge = gyTop >= gyBottom ? WallEdge::Top : WallEdge::Bottom;
    }
    r.secondEdge = edgeFacing(b, outA);
    const Vec3d edgeDir = glm::cross(a.normal, outA);
    const Vec3d ia = -outA;
    const Vec3d ib = normalizedOr(withoutComponent(b.edge(r.secondEdge).inward, edgeDir), outA);
    const Interior in = interiorAngle(ia, ib, a.normal, b.normal);
    r.interiorAngleDeg = in.angleDeg;
    r.facingConsistent = in.facingConsistent;
    return r;
  }
  // Corner contact (or nothing).
  const double gap = (gx >= 0 && gy >= 0) ? std::hypot(gx, gy) : across;
  if (gap > tol) return std::nullopt;
  r.kind = ContactKind::Corner;
  r.gapMm = gap * MM_PER_M;
  r.interiorAngleDeg = 180.0 - angleBetweenDeg(a.normal, b.normal);
  r.facingConsistent = glm::dot(a.normal, b.normal) > 0;
  return r;
}

// Angled (or unaligned) walls: the best pair of roughly parallel edges within the tolerance.
std::optional<WallPairReport> edgePair(const Rect& a, const Rect& b, const AnalysisOptions& opts) {
  const double tol = opts.adjacencyToleranceM;
  const double minParallel = std::cos(EDGE_PARALLEL_TOLERANCE_DEG / DEG_PER_RAD);
  bool found = false;
  double bestDist = 0, bestStretch = 0;
  WallEdge bestEA = WallEdge::Left, bestEB = WallEdge::Left;
  Vec3d bestPA{0.0}, bestPB{0.0};
  for (WallEdge ea : EDGES) {
    const EdgeSeg sa = a.edge(ea);
    const double la = glm::length(sa.p1 - sa.p0);
    if (!(la > 0)) continue;
    const Vec3d u = (sa.p1 - sa.p0) / la;
    for (WallEdge eb : EDGES) {
      const EdgeSeg sb = b.edge(eb);
      const double lb = glm::length(sb.p1 - sb.p0);
      if (!(lb > 0)) continue;
      const Vec3d v = (sb.p1 - sb.p0) / lb;
      if (std::abs(glm::dot(u, v)) < minParallel) continue;
      const double t0 = glm::dot(sb.p0 - sa.p0, u), t1 = glm::dot(sb.p1 - sa.p0, u);
      const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(la, std::max(t0, t1));
      const double stretch = hi - lo;
      if (!(stretch > std::min(tol, 0.5 * std::min(la, lb)))) continue;
      const Vec3d pA = sa.p0 + u * (0.5 * (lo + hi));
      const Vec3d pB = sb.p0 + v * glm::dot(pA - sb.p0, v);
      const double dist = glm::length(pA - pB);
      if (!(dist <= tol)) continue;
      if (!found || dist < bestDist - 1e-12 || (std::abs(dist - bestDist) <= 1e-12 && stretch > bestStretch)) {
        found = true;
        bestDist = dist;
        bestStretch = stretch;
        bestEA = ea;
        bestEB = eb;
        bestPA = pA;
        bestPB = pB;
      }
    }
  }
  WallPairReport r;
  if (!found) {
    const double cd = minCornerDistance(a, b);
    if (!(cd <= tol)) return std::nullopt;
    r.kind = ContactKind::Corner;
    r.gapMm = cd * MM_PER_M;
    r.interiorAngleDeg = 180.0 - angleBetweenDeg(a.normal, b.normal);
    r.facingConsistent = true;  // a corner alone cannot tell a tight concave corner from a flipped wall
    return r;
  }
  r.kind = ContactKind::Edge;
  r.firstEdge = bestEA;
  r.secondEdge = bestEB;
  r.seamLengthM = bestStretch;
  const EdgeSeg sa = a.edge(bestEA), sb = b.edge(bestEB);
  const Vec3d e = glm::normalize(sa.p1 - sa.p0);
  const Vec3d ia = normalizedOr(withoutComponent(sa.inward, e), sa.inward);
  const Vec3d ib = normalizedOr(withoutComponent(sb.inward, e), sb.inward);
  const Interior in = interiorAngle(ia, ib, a.normal, b.normal);
  r.interiorAngleDeg = in.angleDeg;
  r.facingConsistent = in.facingConsistent;
  const Vec3d d = withoutComponent(bestPA - bestPB, e);  // from B's edge to A's edge, across the seam
  const double c = glm::dot(ia, ib);
  const double sine2 = 1.0 - c * c;
  if (sine2 < FLAT_SINE * FLAT_SINE) {
    if (c < 0) {
      // Flat seam: separation along each wall's outward direction, averaged.
      r.gapMm = 0.5 * (glm::dot(-d, -ia) + glm::dot(d, -ib)) * MM_PER_M;
      r.stepMm = glm::dot(b.centre() - a.centre(), a.normal) * MM_PER_M;
    } else {
      r.gapMm = glm::length(d) * MM_PER_M;  // folded onto each other: just the distance
    }
    return r;
  }
  // The ideal corner X = pA - tA ia = pB - tB ib: solve [ia, -ib] (tA, tB) = pA - pB.
  const double ad = glm::dot(ia, d), bd = glm::dot(ib, d);
  const double tA = (ad - c * bd) / sine2;
  const double tB = -bd + c * tA;
  const double shortest = std::min(tA, tB);
  r.gapMm = (shortest < 0 ? shortest : glm::length(d)) * MM_PER_M;
  return r;
}

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t i, std::size_t j) {
    i = find(i);
    j = find(j);
    if (i != j) parent[std::max(i, j)] = std::min(i, j);
  }
};

}  // namespace

std::string_view wallEdgeName(WallEdge e) noexcept {
  switch (e) {
    case WallEdge::Left: return "left";
    case WallEdge::Right: return "right";
    case WallEdge::Bottom: return "bottom";
    case WallEdge::Top: return "top";
  }
  return "?";
}

WallReport analyzeWall(const WallConfig& wall) noexcept {
  WallReport r;
  const Screen& s = wall.screen;
  r.widthM = s.width;
  r.heightM = s.height;
  r.areaM2 = s.width * s.height;
  r.pitchXMm = wall.pixelWidth > 0 ? s.width / wall.pixelWidth * MM_PER_M : 0.0;
  r.pitchYMm = wall.pixelHeight > 0 ? s.height / wall.pixelHeight * MM_PER_M : 0.0;
  r.centre = s.centre();
  r.normal = s.normal;
  r.headAttached = wall.headAttached;
  return r;
}

std::optional<WallPairReport> analyzeWallPair(const Screen& sa, const Screen& sb, const AnalysisOptions& opts,
                                              std::size_t firstIndex, std::size_t secondIndex) {
  const Rect a(sa), b(sb);
  if (!a.valid || !b.valid || !(opts.adjacencyToleranceM >= 0)) return std::nullopt;
  std::optional<WallPairReport> r;
  const bool sameFacing = angleBetweenDeg(a.normal, b.normal) <= opts.coplanarToleranceDeg;
  bool nearPlane = true;
  for (const Vec3d& q : b.corners())
    nearPlane = nearPlane && std::abs(glm::dot(q - a.ll, a.normal)) <= opts.adjacencyToleranceM;
  const double minAligned = std::cos(opts.coplanarToleranceDeg / DEG_PER_RAD);
  const bool aligned = std::abs(glm::dot(b.right, a.right)) >= minAligned || std::abs(glm::dot(b.right, a.up)) >= minAligned;
  if (sameFacing && nearPlane && aligned)
    r = coplanarPair(a, b, opts);
  else
    r = edgePair(a, b, opts);
  if (r) {
    r->first = firstIndex;
    r->second = secondIndex;
    r->coplanar = std::abs(r->interiorAngleDeg - 180.0) <= opts.coplanarToleranceDeg && r->facingConsistent;
  }
  return r;
}

DisplayAnalysis analyzeDisplay(const DisplayConfig& config, const AnalysisOptions& opts) {
  DisplayAnalysis out;
  const std::size_t n = config.walls.size();
  out.walls.reserve(n);
  for (const WallConfig& w : config.walls) out.walls.push_back(analyzeWall(w));
  DisjointSets sets(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const WallConfig &wi = config.walls[i], &wj = config.walls[j];
      if (wi.headAttached != wj.headAttached) continue;  // different frames: never one seam
      auto r = analyzeWallPair(wi.screen, wj.screen, opts, i, j);
      if (!r) continue;
      if (r->coplanar) sets.join(i, j);
      out.pairs.push_back(*r);
    }
  // Coplanar groups.
  std::vector<std::vector<std::size_t>> groups(n);
  for (std::size_t i = 0; i < n; ++i) groups[sets.find(i)].push_back(i);
  for (const auto& g : groups) {
    if (g.size() < 2) continue;
    CoplanarGroup cg;
    cg.walls = g;
    Vec3d meanNormal{0.0}, centroid{0.0};
    int count = 0;
    for (std::size_t i : g) {
      const Rect r(config.walls[i].screen);
      meanNormal += r.normal;
      for (const Vec3d& p : r.corners()) {
        centroid += p;
        ++count;
      }
    }
    centroid /= static_cast<double>(count);
    meanNormal = normalizedOr(meanNormal, config.walls[g.front()].screen.normal);
    for (std::size_t i : g) {
      const Rect r(config.walls[i].screen);
      cg.normalSpreadDeg = std::max(cg.normalSpreadDeg, angleBetweenDeg(r.normal, meanNormal));
      for (const Vec3d& p : r.corners())
        cg.planarityMm = std::max(cg.planarityMm, std::abs(glm::dot(p - centroid, meanNormal)) * MM_PER_M);
    }
    out.coplanarGroups.push_back(std::move(cg));
  }
  return out;
}

}  // namespace cavern
