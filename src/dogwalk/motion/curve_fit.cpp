#include "dogwalk/motion/curve_fit.h"

#include <algorithm>
#include <cmath>

#include "dogwalk/common/check.h"

namespace dogwalk {
namespace {

constexpr int kStencil = 7;  // samples per local polynomial (degree 6)

// Solves the n x n system a x = b in place (partial pivoting); n <= 8.
template <int N>
std::array<double, N> Solve(std::array<std::array<double, N>, N> a, std::array<double, N> b) {
  for (int col = 0; col < N; ++col) {
    int pivot = col;
    for (int r = col + 1; r < N; ++r) {
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    }
    std::swap(a[col], a[pivot]);
    std::swap(b[col], b[pivot]);
    DOGWALK_CHECK(a[col][col] != 0.0);
    for (int r = col + 1; r < N; ++r) {
      const double f = a[r][col] / a[col][col];
      for (int c = col; c < N; ++c) a[r][c] -= f * a[col][c];
      b[r] -= f * b[col];
    }
  }
  std::array<double, N> x{};
  for (int r = N - 1; r >= 0; --r) {
    double s = b[r];
    for (int c = r + 1; c < N; ++c) s -= a[r][c] * x[c];
    x[r] = s / a[r][r];
  }
  return x;
}

// Slope and curvature at x0 of the degree-6 polynomial through 7 points.
void LocalDerivatives(const std::array<double, kStencil>& xs, const std::array<double, kStencil>& ys,
                      double x0, double& slope, double& curvature) {
  // Scale the abscissa for conditioning.
  double scale = 0;
  for (double x : xs) scale = std::max(scale, std::fabs(x - x0));
  std::array<std::array<double, kStencil>, kStencil> a{};
  std::array<double, kStencil> b{};
  for (int r = 0; r < kStencil; ++r) {
    const double t = (xs[r] - x0) / scale;
    double p = 1;
    for (int c = 0; c < kStencil; ++c) {
      a[r][c] = p;
      p *= t;
    }
    b[r] = ys[r];
  }
  const std::array<double, kStencil> c = Solve<kStencil>(a, b);
  slope = c[1] / scale;
  curvature = 2 * c[2] / (scale * scale);
}

}  // namespace

PiecewiseQuintic PiecewiseQuintic::FitOpen(std::span<const double> x, std::span<const double> y) {
  return Build(x, y, false, 0);
}

PiecewiseQuintic PiecewiseQuintic::FitPeriodic(std::span<const double> x,
                                               std::span<const double> y, double period) {
  return Build(x, y, true, period);
}

PiecewiseQuintic PiecewiseQuintic::Build(std::span<const double> x, std::span<const double> y,
                                         bool periodic, double period) {
  const int n = static_cast<int>(x.size());
  DOGWALK_CHECK_EQ(x.size(), y.size());
  DOGWALK_CHECK_GE(n, kStencil);
  for (int i = 1; i < n; ++i) DOGWALK_CHECK_LT(x[i - 1], x[i]);
  if (periodic) DOGWALK_CHECK_LT(x[n - 1] - x[0], period);

  // Sample i extended periodically: index any integer, x shifted by periods.
  auto sample_x = [&](int i) {
    const int wraps = static_cast<int>(std::floor(static_cast<double>(i) / n));
    return x[i - wraps * n] + wraps * period;
  };
  auto sample_y = [&](int i) {
    const int wraps = static_cast<int>(std::floor(static_cast<double>(i) / n));
    return y[i - wraps * n];
  };

  std::vector<double> d1(n), d2(n);
  for (int k = 0; k < n; ++k) {
    int first = k - kStencil / 2;
    if (!periodic) first = std::clamp(first, 0, n - kStencil);
    std::array<double, kStencil> xs{}, ys{};
    for (int j = 0; j < kStencil; ++j) {
      xs[j] = sample_x(first + j);
      ys[j] = sample_y(first + j);
    }
    LocalDerivatives(xs, ys, x[k], d1[k], d2[k]);
  }

  PiecewiseQuintic curve;
  curve.periodic_ = periodic;
  curve.period_ = period;
  const int pieces = periodic ? n : n - 1;
  for (int k = 0; k < pieces; ++k) {
    const int k1 = (k + 1) % n;
    const double x0 = x[k];
    const double x1 = (k + 1 < n) ? x[k + 1] : x[0] + period;
    const double h = x1 - x0;
    const double f0 = y[k], f1 = y[k1];
    const double v0 = h * d1[k], v1 = h * d1[k1];
    const double a0 = h * h * d2[k], a1 = h * h * d2[k1];
    const double df = f1 - f0;
    Piece p;
    p.x0 = x0;
    p.inv_h = 1.0 / h;
    p.c = {f0,
           v0,
           0.5 * a0,
           10 * df - 6 * v0 - 4 * v1 - 1.5 * a0 + 0.5 * a1,
           -15 * df + 8 * v0 + 7 * v1 + 1.5 * a0 - a1,
           6 * df - 3 * v0 - 3 * v1 - 0.5 * a0 + 0.5 * a1};
    curve.pieces_.push_back(p);
    curve.knots_.push_back(x0);
  }
  curve.knots_.push_back(periodic ? x[0] + period : x[n - 1]);
  return curve;
}

int PiecewiseQuintic::Locate(double& x) const {
  if (periodic_) {
    const double start = knots_.front();
    x = start + (x - start) - period_ * std::floor((x - start) / period_);
    if (x >= knots_.back()) x = start;  // floor rounding at the very end
  }
  // upper_bound over piece starts: last piece whose start <= x.
  const auto it = std::upper_bound(knots_.begin(), knots_.end() - 1, x);
  int i = static_cast<int>(it - knots_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(pieces_.size()) - 1);
}

double PiecewiseQuintic::ValueInPiece(int piece, double x) const {
  const Piece& p = pieces_[piece];
  const double t = (x - p.x0) * p.inv_h;
  const auto& c = p.c;
  return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
}

double PiecewiseQuintic::Value(double x) const {
  const Piece& p = pieces_[Locate(x)];
  const double t = (x - p.x0) * p.inv_h;
  const auto& c = p.c;
  return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
}

double PiecewiseQuintic::Slope(double x) const {
  const Piece& p = pieces_[Locate(x)];
  const double t = (x - p.x0) * p.inv_h;
  const auto& c = p.c;
  return p.inv_h * (c[1] + t * (2 * c[2] + t * (3 * c[3] + t * (4 * c[4] + t * 5 * c[5]))));
}

double PiecewiseQuintic::Curvature(double x) const {
  const Piece& p = pieces_[Locate(x)];
  const double t = (x - p.x0) * p.inv_h;
  const auto& c = p.c;
  return p.inv_h * p.inv_h * (2 * c[2] + t * (6 * c[3] + t * (12 * c[4] + t * 20 * c[5])));
}

std::array<double, 6> FitPinnedQuintic(std::span<const double> x, std::span<const double> y) {
  const size_t n = x.size();
  DOGWALK_CHECK_EQ(n, y.size());
  DOGWALK_CHECK_GE(n, 6u);
  // y = line(x) + (x - xa)(x - xb) q(x), q cubic in s = (x - xa) / (xb - xa):
  // least squares for q's 4 coefficients, then expand to powers of x.
  const double xa = x[0], xb = x[n - 1], w = xb - xa;
  std::array<std::array<double, 4>, 4> ata{};
  std::array<double, 4> atb{};
  for (size_t i = 0; i < n; ++i) {
    const double s = (x[i] - xa) / w;
    const double line = y[0] + s * (y[n - 1] - y[0]);
    const double base = s * (s - 1);
    std::array<double, 4> row{};
    double p = base;
    for (int c = 0; c < 4; ++c) {
      row[c] = p;
      p *= s;
    }
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) ata[r][c] += row[r] * row[c];
      atb[r] += row[r] * (y[i] - line);
    }
  }
  const std::array<double, 4> q = Solve<4>(ata, atb);
  // Polynomial in s: line + (s^2 - s)(q0 + q1 s + q2 s^2 + q3 s^3).
  std::array<double, 6> cs{};
  cs[0] = y[0];
  cs[1] = y[n - 1] - y[0];
  for (int k = 0; k < 4; ++k) {
    cs[k + 2] += q[k];
    cs[k + 1] -= q[k];
  }
  // Re-expand in x: s = (x - xa) / w.
  std::array<double, 6> cx{};
  // binomial expansion of ((x - xa)/w)^k
  for (int k = 0; k < 6; ++k) {
    double binom = 1;
    for (int j = 0; j <= k; ++j) {
      // term: C(k, j) x^j (-xa)^(k-j) / w^k
      cx[j] += cs[k] * binom * std::pow(-xa, k - j) / std::pow(w, k);
      binom = binom * (k - j) / (j + 1);
    }
  }
  return cx;
}

double EvalPolynomial(const std::array<double, 6>& c, double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
}

}  // namespace dogwalk
