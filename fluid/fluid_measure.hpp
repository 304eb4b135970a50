// Measurements on the fluid state: the probes and checks of the fluid cases.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "common/neighbour_list.hpp"
#include "common/reference_curve.hpp"
#include "common/vec.hpp"
#include "fluid/mps_kernels.hpp"

namespace mpsfsi {

// Leading edge of a dam break: the largest x of the fluid particles whose
// centre lies within `band` (m) above floor_y and that have at least
// min_neighbours neighbours in `nd` (so a lone splashed particle does not
// count), plus half a spacing l0/2 (a particle stands for the cell around it).
// Returns -inf when no particle qualifies.
double leading_edge(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                    double floor_y, double band, int min_neighbours, double l0);

// Pressure at a point: the average of the pressure of fluid and wall
// particles within `radius` of x, weighted by w(|x_i - x|) of Eq. (6) with
// re = radius. Returns NaN when none is within the radius.
double pressure_at_point(std::span<const Role> role, std::span<const Vec2> pos, std::span<const double> p,
                         Vec2 x, double radius);

// The dam-break check's error (docs/fluid.md, "Checks"): a run's front history
// (t, front x) against a reference curve ref (T, Z), Z = (front - wall_x)/L,
// T = t sqrt(2 g / L):
//   RMS = sqrt( sum_k (Z(T_k / stretch) - Z_k)^2 / sum_k Z_k^2 )
// over the reference points with 0 < T_k <= t_max that the history covers, Z
// interpolated linearly in the history (stretch = 1: the check; stretch > 1:
// the reference's time axis divided by stretch, a diagnostic). `points` gets
// the number of points used; NaN when none is.
struct FrontGeometry {
  double column_width = 0.0;  // L, m
  double wall_x = 0.0;        // m
  double g = 9.81;            // m/s^2
  double t_max = 3.0;         // largest T compared
};
double front_rms(const std::vector<std::pair<double, double>>& front, const Curve& ref, const FrontGeometry& geo,
                 double stretch, int& points);

// Linear wave-maker theory (refdata README): piston stroke S makes waves of
// height H = S 2 (cosh 2kh - 1)/(sinh 2kh + 2kh), with k from the dispersion
// relation omega^2 = g k tanh(kh) (solved by Newton's method).
double wave_number(double omega, double depth, double g);
double piston_wave_height(double stroke, double omega, double depth, double g);

}  // namespace mpsfsi
