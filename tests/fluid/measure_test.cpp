// Known answers of the piston motion (Eq. 36), wave theory and measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "common/gauge.hpp"
#include "fluid/fluid_measure.hpp"
#include "tests/fluid/fluid_test_util.hpp"
#include "fluid/moving_wall.hpp"

namespace mpsfsi {
namespace {

TEST(Piston, BothPhaseFormsOfEq36) {
  MovingWallConfig m;
  m.amplitude = 0.01;
  m.period = 1.0;
  m.phase = PistonPhase::two_pi;
  EXPECT_NEAR(piston_displacement(m, 0.25), 0.01, 1e-15);  // sin(2 pi / 4) = 1
  EXPECT_NEAR(piston_velocity(m, 0.0), 0.01 * 2.0 * std::numbers::pi, 1e-15);
  m.phase = PistonPhase::paper;  // sin(t/T): the crest comes at t = pi/2 T
  EXPECT_NEAR(piston_displacement(m, std::numbers::pi / 2.0), 0.01, 1e-15);
  EXPECT_NEAR(piston_velocity(m, 0.0), 0.01, 1e-15);
  // Ramp: half amplitude halfway; velocity is the derivative (central difference, O(h^2) ~ 1e-10).
  m.phase = PistonPhase::two_pi;
  m.ramp = 2.0;
  EXPECT_NEAR(piston_displacement(m, 0.25), (0.25 / 2.0) * 0.01, 1e-15);  // a(t) = t/ramp, sin = 1
  const double h = 1e-5, t = 0.7;
  const double fd = (piston_displacement(m, t + h) - piston_displacement(m, t - h)) / (2 * h);
  EXPECT_NEAR(piston_velocity(m, t), fd, 1e-8);
}

TEST(WaveTheory, DispersionAndRefdataWavelength) {
  const double g = 9.81, w = 2.0 * std::numbers::pi;  // T = 1 s
  const double k = wave_number(w, 0.3, g);
  EXPECT_NEAR(w * w, g * k * std::tanh(k * 0.3), 1e-10);  // Newton to machine precision
  // refdata README: h = 0.3 m, T = 1 s -> L = 1.3729 m (4 digits given).
  EXPECT_NEAR(2.0 * std::numbers::pi / k, 1.3729, 5e-5);
  // Shallow-water limit H/S -> kh (next term O(kh^3)); deep-water limit H/S -> 2.
  const double ws = 0.01 * std::sqrt(g * 1.0);  // kh ~ 0.01 at h = 1
  const double kh = wave_number(ws, 1.0, g);
  EXPECT_NEAR(piston_wave_height(1.0, ws, 1.0, g) / kh, 1.0, 1e-3);  // O(kh^2) = 1e-4 correction
  EXPECT_NEAR(piston_wave_height(1.0, w, 10.0, g), 2.0, 1e-6);      // kh = 40: exp(-80) corrections
}

// The dam-break check's RMS (front_rms) on a front with a known answer: the
// front x(t) = wall_x + L (1 + a T), T = t sqrt(2 g / L), so Z(T) = 1 + a T.
TEST(Measure, FrontRmsOfAKnownFront) {
  const FrontGeometry geo{0.1, -0.0025, 9.81, 3.0};
  const double tscale = std::sqrt(2.0 * geo.g / geo.column_width), a = 0.8;
  std::vector<std::pair<double, double>> front;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.003 * k;  // to T = 4.2
    front.emplace_back(t, geo.wall_x + geo.column_width * (1.0 + a * t * tscale));
  }
  Curve ref;
  for (double T : {0.0, 0.5, 1.0, 2.0, 3.0, 3.5}) {  // T = 0 and T > t_max are left out
    ref.x.push_back(T);
    ref.y.push_back(1.0 + a * T);
  }
  int points = 0;
  EXPECT_NEAR(front_rms(front, ref, geo, 1.0, points), 0.0, 1e-12);
  EXPECT_EQ(points, 4);
  // A reference 10% higher everywhere: RMS = 0.1 / 1.1 exactly.
  Curve high = ref;
  for (double& z : high.y) z *= 1.1;
  EXPECT_NEAR(front_rms(front, high, geo, 1.0, points), 0.1 / 1.1, 1e-12);
  // A reference whose time axis runs 1.2x slower: Z_ref(T) = 1 + a T / 1.2.
  // The check sees a gap; with stretch 1.2 it vanishes (the note's diagnostic).
  Curve slow = ref;
  for (std::size_t k = 0; k < slow.x.size(); ++k) slow.y[k] = 1.0 + a * slow.x[k] / 1.2;
  EXPECT_GT(front_rms(front, slow, geo, 1.0, points), 0.05);
  EXPECT_NEAR(front_rms(front, slow, geo, 1.2, points), 0.0, 1e-12);
  // A history that stops at T = 1.5 covers two points; none at all: NaN.
  front.resize(static_cast<std::size_t>(1.5 / tscale / 0.003) + 1);
  EXPECT_NEAR(front_rms(front, ref, geo, 1.0, points), 0.0, 1e-12);
  EXPECT_EQ(points, 2);
  EXPECT_TRUE(std::isnan(front_rms({}, ref, geo, 1.0, points)));
  EXPECT_EQ(points, 0);
}

TEST(Measure, FrontGaugeAndPointPressure) {
  const double l0 = 0.01;
  auto pos = test::lattice(10, 5, l0);  // x in [0, 0.09], y in [0, 0.04]
  std::vector<Role> role(pos.size(), Role::fluid);
  auto nl = test::list_for(pos, 2.1 * l0);
  EXPECT_NEAR(leading_edge(nl, role, pos, 0.0, 2.0 * l0, 2, l0), 0.095, 1e-12);  // 0.09 + l0/2
  const std::vector<Kind> kind(pos.size(), Kind::fluid);
  EXPECT_NEAR(read_gauge(kind, pos, 0.05, l0).elevation, 0.045, 1e-12);  // 0.04 + l0/2
  EXPECT_EQ(read_gauge(kind, pos, 0.052, l0).count, 10u);  // the columns x = 0.05, 0.06 (5 rows each)
  // Pressure linear in y: a symmetric weighted average at a lattice row returns the row's value.
  std::vector<double> p(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) p[i] = 100.0 * pos[i].y;
  EXPECT_NEAR(pressure_at_point(role, pos, p, {0.045, 0.02}, 2.1 * l0), 2.0, 1e-12);  // symmetric about y=0.02
}

}  // namespace
}  // namespace mpsfsi
