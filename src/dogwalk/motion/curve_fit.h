// Fitting sampled joint angles into smooth functions of the cycle phase
// (paper 5.1: "interpolate the joint angles with a quintic polynomial, making a
// periodic function"). The fit is a piecewise quintic Hermite curve: one
// quintic per sample interval whose value, slope and curvature at every knot
// come from a local degree-6 polynomial through the 7 nearest samples. So the
// curve interpolates every sample, is C2 everywhere (including the wrap of a
// periodic curve) and reproduces any polynomial of degree <= 5 exactly.
#pragma once

#include <array>
#include <span>
#include <vector>

namespace dogwalk {

class PiecewiseQuintic {
 public:
  PiecewiseQuintic() = default;

  // Fits samples (x_i, y_i), x strictly increasing, at least 7 samples.
  // Periodic: the curve repeats with `period` (> x_back - x_front; the sample at
  // x_front + period is implied equal to y_front, so do not pass it).
  // Programmer errors (too few samples, unsorted x) abort.
  static PiecewiseQuintic FitOpen(std::span<const double> x, std::span<const double> y);
  static PiecewiseQuintic FitPeriodic(std::span<const double> x, std::span<const double> y,
                                      double period);

  // Value and derivatives at x. Periodic curves wrap x into their period; open
  // curves extrapolate with the end pieces' polynomials.
  double Value(double x) const;
  double Slope(double x) const;      // dy/dx
  double Curvature(double x) const;  // d2y/dx2

  // For several curves fitted on the same knots: find the piece once
  // (Locate wraps x in place), then evaluate each curve in it.
  int Locate(double& x) const;
  double ValueInPiece(int piece, double wrapped_x) const;

  bool periodic() const { return periodic_; }
  double period() const { return period_; }
  const std::vector<double>& knots() const { return knots_; }

 private:
  struct Piece {
    double x0 = 0, inv_h = 1;       // piece start and 1 / its width
    std::array<double, 6> c{};      // y = sum c_k t^k, t = (x - x0) * inv_h
  };
  static PiecewiseQuintic Build(std::span<const double> x, std::span<const double> y,
                                bool periodic, double period);

  std::vector<double> knots_;  // piece starts, plus the end of the last piece
  std::vector<Piece> pieces_;
  bool periodic_ = false;
  double period_ = 0;
};

// A single least-squares quintic through samples, pinned to the first and last
// sample (the paper's one-polynomial-per-phase fit). Kept for comparison in
// the fit report. At least 6 samples. Returns coefficients c0..c5 in x.
std::array<double, 6> FitPinnedQuintic(std::span<const double> x, std::span<const double> y);
double EvalPolynomial(const std::array<double, 6>& c, double x);

}  // namespace dogwalk
