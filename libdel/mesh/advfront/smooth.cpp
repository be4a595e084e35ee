#include "libdel/mesh/advfront/smooth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "libdel/mesh/advfront/predicates.hpp"

namespace del::advfront {
namespace {

// The cells around the moving node p as fixed triangles (a, b, c) with (a, b, c, p) positive,
// reduced to what the objective needs: 6 V = n . p - n . a with n = (b - a) x (c - a), and
// S = (sum of the fixed edges squared + |a|^2 + |b|^2 + |c|^2) - 2 p . (a + b + c) + 3 |p|^2.
struct StarCell {
  Vec3 n;
  double na;
  Vec3 sum;      // a + b + c
  double fixed;  // |b-a|^2 + |c-a|^2 + |c-b|^2 + |a|^2 + |b|^2 + |c|^2
};
struct Star {
  Vec3 origin;  // the node's start: coordinates relative to it keep the expansions above exact
                // to rounding of the local edge lengths, not of the distance from the axes
  std::vector<StarCell> cell;
};

struct Eval {
  double f = 0;      // sum of 1/q
  double worst = 1;  // (1 / smallest mean ratio)^3: compared, never needed as q (no cube root)
  Vec3 grad = Vec3::Zero();
};

// Even permutations that bring vertex i of a cell to the last place (orientation kept).
constexpr int kToLast[4][4] = {{1, 3, 2, 0}, {0, 2, 3, 1}, {1, 0, 3, 2}, {0, 1, 2, 3}};

Eval evaluate(const Star& s, const Vec3& position, bool with_grad) {
  const Vec3 p = position - s.origin;
  Eval e;
  double worst = 1;  // largest (1/q)^3
  const double pp = p.squaredNorm();
  for (const StarCell& sc : s.cell) {
    const double v = (sc.n.dot(p) - sc.na) / 6.0;
    if (v <= 0) {
      e.f = std::numeric_limits<double>::infinity();
      e.worst = std::numeric_limits<double>::infinity();
      return e;
    }
    const double S = sc.fixed - 2.0 * p.dot(sc.sum) + 3.0 * pp;
    // (1/q)^3 = S^3 / (1728 (3V)^2): no cube root.
    const double inv3 = S * S * S / (1728.0 * 9.0 * v * v);
    e.f += inv3;
    worst = std::max(worst, inv3);
    if (with_grad) e.grad += inv3 * (6.0 * (3.0 * p - sc.sum) / S - 2.0 * (sc.n / 6.0) / v);
  }
  e.worst = worst;
  return e;
}

}  // namespace

bool smooth_node(CellSet& m, int k, int iterations) {
  const auto& around = m.node_cells[k];
  if (around.empty() || k < m.n_fixed) return false;
  Star s;
  s.origin = m.x[k];
  double l2 = 0;
  for (int t : around) {
    const Cell& c = m.cells[t];
    int i = 0;
    while (c[i] != k) ++i;
    const Cell r{c[kToLast[i][0]], c[kToLast[i][1]], c[kToLast[i][2]], c[kToLast[i][3]]};
    const Vec3 a = m.x[r[0]] - s.origin, b = m.x[r[1]] - s.origin, cc = m.x[r[2]] - s.origin;
    const Vec3 n = (b - a).cross(cc - a);
    s.cell.push_back({n, n.dot(a), a + b + cc,
                      (b - a).squaredNorm() + (cc - a).squaredNorm() + (cc - b).squaredNorm() + a.squaredNorm() +
                          b.squaredNorm() + cc.squaredNorm()});
    l2 += a.squaredNorm() + b.squaredNorm() + cc.squaredNorm();
  }
  const double L = std::sqrt(l2 / (3.0 * around.size()));
  const Vec3 start = m.x[k];
  Vec3 p = start;
  Eval cur = evaluate(s, p, true);
  if (!std::isfinite(cur.f)) return false;
  bool moved = false;
  for (int it = 0; it < iterations; ++it) {
    const double g = cur.grad.norm();
    if (!(g > 1e-12 * cur.f / L)) break;
    const Vec3 dir = -cur.grad / g;
    // First step: the one a quadratic model along dir would take, capped at a fifth of the
    // local edge (a larger jump leaves the convex region of the objective).
    double step = std::min(0.2 * L, cur.f / g);
    // At most four trials, each after the first at the minimum of the quadratic through f(0),
    // f'(0) = -g and the last trial, kept within [0.1, 0.5] of the last step (backtracking
    // with quadratic interpolation, Nocedal & Wright, Numerical Optimization, 2006, sec. 3.5).
    // Eight plain halvings spent 80 % of all evaluations on line searches that failed anyway
    // (the node was at its optimum already) and reached only L / 1280.
    bool ok = false;
    for (int back = 0; back < 4 && !ok; ++back) {
      const Vec3 trial = p + step * dir;
      const Eval e = evaluate(s, trial, true);
      if (!(e.f < cur.f - 1e-12 * cur.f) || e.worst > cur.worst) {
        const double curvature = e.f - cur.f + g * step;  // f(step) - (f(0) + f'(0) step)
        const double quad = std::isfinite(e.f) && curvature > 0 ? g * step * step / (2 * curvature) : 0.25 * step;
        step = std::clamp(quad, 0.1 * step, 0.5 * step);
        continue;
      }
      // Exact check of the cells that matter (the floating volume test above can be fooled by
      // rounding on nearly flat cells).
      m.x[k] = trial;
      bool positive = true;
      for (int t : around) positive = positive && m.orientation(m.cells[t]) > 0;
      m.x[k] = p;
      if (!positive) {
        step *= 0.25;
        continue;
      }
      p = trial;
      cur = e;
      ok = true;
    }
    if (!ok) break;
    moved = true;
  }
  if (!moved) return false;
  m.x[k] = p;
  for (int t : around) m.q[t] = m.quality(m.cells[t]);
  return true;
}

}  // namespace del::advfront
