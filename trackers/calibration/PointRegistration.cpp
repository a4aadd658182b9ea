// Rigid (optionally scaled) registration of measured tracker points to room points by Horn's quaternion method.
#include "cavern/trackers/calibration/PointRegistration.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cavern {
namespace {

// Cyclic Jacobi eigen-decomposition of a symmetric n x n matrix (n <= 4), to full double precision.
template <int N>
void jacobiEigen(std::array<std::array<double, N>, N> a, std::array<double, N>& values,
                 std::array<std::array<double, N>, N>& vectors) {  // vectors[k] = k-th eigenvector
  std::array<std::array<double, N>, N> v{};
  for (int i = 0; i < N; ++i) v[i][i] = 1.0;
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0, total = 0.0;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) (i == j ? total : off) += a[i][j] * a[i][j];
    if (off <= 1e-32 * (total + off) || off == 0.0) break;
    for (int p = 0; p < N; ++p)
      for (int q = p + 1; q < N; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < N; ++k) {  // A <- A J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < N; ++k) {  // A <- J^T A (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < N; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  for (int k = 0; k < N; ++k) {
    values[k] = a[k][k];
    for (int i = 0; i < N; ++i) vectors[k][i] = v[i][k];
  }
}

bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

PointRegistration registerPoints(std::span<const PointPair> pairs, bool estimateScale) {
  PointRegistration r;
  if (pairs.size() < 3) {
    r.problem = "needs at least 3 point pairs";
    return r;
  }
  Vec3d ct(0.0), cr(0.0);
  for (const PointPair& p : pairs) {
    if (!finite(p.tracker) || !finite(p.room)) {
      r.problem = "a point is not finite";
      return r;
    }
    ct += p.tracker;
    cr += p.room;
  }
  const double n = double(pairs.size());
  ct /= n;
  cr /= n;
  // Cross-covariance S[a][b] = sum t'_a r'_b and the scatter of the tracker points.
  double s[3][3] = {};
  std::array<std::array<double, 3>, 3> scatter{};
  double tNorm = 0.0;
  for (const PointPair& p : pairs) {
    const Vec3d t = p.tracker - ct, q = p.room - cr;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        s[a][b] += t[a] * q[b];
        scatter[a][b] += t[a] * t[b];
      }
    tNorm += glm::dot(t, t);
  }
  std::array<double, 3> spread;
  std::array<std::array<double, 3>, 3> axes;
  jacobiEigen<3>(scatter, spread, axes);
  std::sort(spread.begin(), spread.end());
  if (!(spread[1] > 1e-12 * std::max(spread[2], 1e-300)) || !(tNorm > 0.0)) {
    r.problem = "the points are collinear (or coincide): a rotation about their line is undetermined";
    return r;
  }
  const double sxx = s[0][0], sxy = s[0][1], sxz = s[0][2], syx = s[1][0], syy = s[1][1], syz = s[1][2],
               szx = s[2][0], szy = s[2][1], szz = s[2][2];
  const std::array<std::array<double, 4>, 4> nm{{
      {sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
      {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
      {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
      {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz},
  }};
  std::array<double, 4> values;
  std::array<std::array<double, 4>, 4> vectors;
  jacobiEigen<4>(nm, values, vectors);
  const int best = int(std::max_element(values.begin(), values.end()) - values.begin());
  Quatd q(vectors[best][0], vectors[best][1], vectors[best][2], vectors[best][3]);
  q = glm::normalize(q);
  if (q.w < 0.0) q = -q;
  double scale = 1.0;
  if (estimateScale) {
    double num = 0.0;
    for (const PointPair& p : pairs) num += glm::dot(p.room - cr, q * (p.tracker - ct));
    scale = num / tNorm;
  }
  r.roomFromTracker.orientation = q;
  r.roomFromTracker.position = cr - scale * (q * ct);
  r.scale = scale;
  double sum = 0.0;
  for (const PointPair& p : pairs) {
    const double e = glm::length(p.room - (r.roomFromTracker.position + scale * (q * p.tracker)));
    sum += e * e;
    r.maxError = std::max(r.maxError, e);
  }
  r.rmsError = std::sqrt(sum / n);
  r.ok = true;
  return r;
}

}  // namespace cavern
