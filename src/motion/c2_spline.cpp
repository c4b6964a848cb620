#include "motion/c2_spline.h"

#include "motion/curve.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>

namespace flythrough {

namespace {

// One row of a tridiagonal system: sub * x[i-1] + diag * x[i] + super * x[i+1] = rhs.
struct Row {
  double sub = 0, diag = 1, super = 0;
  dvec3 rhs{0};
};

// Thomas algorithm; the C2 systems are strictly diagonally dominant, so no pivoting is needed.
std::vector<dvec3> solve_tridiagonal(std::vector<Row> rows) {
  const size_t n = rows.size();
  for (size_t i = 1; i < n; ++i) {
    const double w = rows[i].sub / rows[i - 1].diag;
    rows[i].diag -= w * rows[i - 1].super;
    rows[i].rhs -= w * rows[i - 1].rhs;
  }
  std::vector<dvec3> x(n);
  x[n - 1] = rows[n - 1].rhs / rows[n - 1].diag;
  for (size_t i = n - 1; i-- > 0;) x[i] = (rows[i].rhs - rows[i].super * x[i + 1]) / rows[i].diag;
  return x;
}

// The C2 condition at inner knot i of a run, in the derivatives D = dP/dx (x the knot parameter):
// h[i] D[i-1] + 2 (h[i-1] + h[i]) D[i] + h[i-1] D[i+1] = 3 (h[i] d[i-1] + h[i-1] d[i]), d the chord slopes.
Row inner_row(const dvec3& q0, const dvec3& q1, const dvec3& q2, double h0, double h1) {
  const dvec3 d0 = (q1 - q0) / h0, d1 = (q2 - q1) / h1;
  return {h1, 2 * (h0 + h1), h0, 3.0 * (h1 * d0 + h0 * d1)};
}

double interval(const dvec3& a, const dvec3& b, double alpha) { return std::pow(glm::length(b - a), alpha); }

// The knots of a curve from `first` over `segments` segments (indices modulo n for a closed curve).
struct Run {
  std::vector<dvec3> q;
  std::vector<double> h;
  std::vector<size_t> index;  // knot index of q[j]
};

Run make_run(std::span<const KnotSpec> knots, size_t first, size_t segments, double alpha) {
  Run run;
  for (size_t j = 0; j <= segments; ++j) {
    run.index.push_back((first + j) % knots.size());
    run.q.push_back(knots[run.index.back()].p);
  }
  for (size_t j = 0; j < segments; ++j) run.h.push_back(interval(run.q[j], run.q[j + 1], alpha));
  return run;
}

// Solves one run, clamped where its end knots give the tangent for the run's side, and writes the
// local-parameter tangents (dP/du = h dP/dx) of its segments into `out`.
void solve_run(std::span<const KnotSpec> knots, const Run& run, std::vector<KnotTangents>& out) {
  const size_t m = run.h.size();
  const KnotSpec& first = knots[run.index.front()];
  const KnotSpec& last = knots[run.index.back()];
  std::optional<dvec3> start, end;
  if (first.out) start = *first.out / run.h.front();
  if (last.in) end = *last.in / run.h.back();
  const std::vector<dvec3> d = c2_open_derivatives(run.q, run.h, start ? &*start : nullptr, end ? &*end : nullptr);
  for (size_t j = 0; j < m; ++j) {
    out[run.index[j]].out = run.h[j] * d[j];
    out[run.index[j + 1]].in = run.h[j] * d[j + 1];
  }
  // The given tangents exactly as written (h * (t / h) may differ from t in the last bit).
  if (first.out) out[run.index.front()].out = *first.out;
  if (last.in) out[run.index.back()].in = *last.in;
}

bool gives_tangent(const KnotSpec& knot) { return knot.in.has_value() || knot.out.has_value(); }

}  // namespace

std::vector<dvec3> c2_open_derivatives(std::span<const dvec3> q, std::span<const double> h, const dvec3* start,
                                       const dvec3* end) {
  const size_t m = h.size();
  std::vector<Row> rows(m + 1);
  // Natural end: P''(x0) = 0 gives 2 D0 + D1 = 3 d0 (and D[m-1] + 2 D[m] = 3 d[m-1] at the other end).
  rows[0] = start ? Row{0, 1, 0, *start} : Row{0, 2, 1, 3.0 * (q[1] - q[0]) / h[0]};
  for (size_t i = 1; i < m; ++i) rows[i] = inner_row(q[i - 1], q[i], q[i + 1], h[i - 1], h[i]);
  rows[m] = end ? Row{0, 1, 0, *end} : Row{1, 2, 0, 3.0 * (q[m] - q[m - 1]) / h[m - 1]};
  return solve_tridiagonal(std::move(rows));
}

std::vector<dvec3> c2_periodic_derivatives(std::span<const dvec3> q, std::span<const double> h) {
  const size_t n = q.size();
  std::vector<Row> rows(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    rows[i] = inner_row(q[prev], q[i], q[next], h[prev], h[i]);
  }
  // Cyclic system by Sherman-Morrison (Numerical Recipes' cyclic): corner terms top-right rows[0].sub
  // (on D[n-1]) and bottom-left rows[n-1].super (on D[0]) become a rank-one correction.
  const double top = rows[0].sub, bottom = rows[n - 1].super, gamma = -rows[0].diag;
  std::vector<Row> base = rows;
  base[0].sub = base[n - 1].super = 0;
  base[0].diag -= gamma;
  base[n - 1].diag -= bottom * top / gamma;
  const std::vector<dvec3> x = solve_tridiagonal(base);
  for (Row& row : base) row.rhs = dvec3(0);
  base[0].rhs = dvec3(gamma);
  base[n - 1].rhs = dvec3(bottom);
  const std::vector<dvec3> z = solve_tridiagonal(base);
  const dvec3 factor = (x[0] + top * x[n - 1] / gamma) / (1.0 + z[0] + top * z[n - 1] / gamma);
  std::vector<dvec3> d(n);
  for (size_t i = 0; i < n; ++i) d[i] = x[i] - factor * z[i];
  return d;
}

std::vector<KnotTangents> c2_knot_tangents(std::span<const KnotSpec> knots, double alpha, bool closed) {
  const size_t n = knots.size();
  std::vector<KnotTangents> tangents(n);
  std::vector<size_t> splits;  // inner knots that give a tangent: the spline's C2 runs end there
  for (size_t i = closed ? 0 : 1; i + (closed ? 0 : 1) < n; ++i)
    if (gives_tangent(knots[i])) splits.push_back(i);
  if (closed && splits.empty()) {
    const Run run = make_run(knots, 0, n, alpha);
    const std::vector<dvec3> d = c2_periodic_derivatives(std::span(run.q).first(n), run.h);
    for (size_t i = 0; i < n; ++i) tangents[i] = {run.h[(i + n - 1) % n] * d[i], run.h[i] * d[i]};
    return tangents;
  }
  if (!closed) {
    splits.insert(splits.begin(), 0);
    splits.push_back(n - 1);
  } else {
    splits.push_back(splits.front() + n);  // the last run wraps around to the first split knot
  }
  for (size_t k = 0; k + 1 < splits.size(); ++k)
    solve_run(knots, make_run(knots, splits[k], splits[k + 1] - splits[k], alpha), tangents);
  return tangents;
}

}  // namespace flythrough
