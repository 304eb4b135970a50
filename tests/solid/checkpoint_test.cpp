// Checkpoint round trips of the solid model (SolidModel::save_state / load_state): a
// model rebuilt from the same inputs and loaded from a saved state must continue
// bitwise like the saved one (restart = uninterrupted run), for the visco-plastic
// static scheme with broken bonds, Newmark and the explicit scheme.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

#include "solid/solid_model.hpp"
#include "solid_test_util.hpp"

namespace mpsfsi {
namespace {

constexpr int kNx = 6, kNy = 12;
constexpr double kL0 = 0.25;

// A 6 x 12 visco-plastic bar (the viscoplastic_bar case's material): bottom row fixed,
// top row pulled up with 30 N/mm² (sigma_Y = 20, so it flows), optional damping.
std::unique_ptr<SolidModel> make_bar() {
  const auto p = test::lattice(kNx, kNy, kL0);
  const std::size_t n = p.size();
  auto m = std::make_unique<SolidModel>(test::lattice_bonds(p, kL0, 3.0),
                                        std::vector<Lame>(n, lame_constants(1e4, 0.0, Plane::stress)),
                                        std::vector<double>(n, 1.0),
                                        std::vector<ViscoPlastic>(n, ViscoPlastic{20.0, 1e-3, 0.0}), Plane::stress,
                                        std::vector<double>(n, 0.0));
  for (int a = 0; a < kNx; ++a) {
    m->fix(static_cast<std::size_t>(a), 1, 0.0);
    if (a == 0) m->fix(0, 0, 0.0);
  }
  m->set_damping(0.5);
  return m;
}

void load_top(SolidModel& m) {
  m.clear_force();
  for (int a = 0; a < kNx; ++a)  // 30 N/mm² on a kNx l0 wide edge, split equally
    m.add_point_force(static_cast<std::size_t>((kNy - 1) * kNx + a), Vec2{0.0, 30.0 * kNx * kL0 / kNx});
}

// Bitwise comparison of every piece of state a later step or output reads.
void expect_same_state(const SolidModel& a, const SolidModel& b, const std::string& what) {
  // Exact equality: a restart must reproduce the run's bytes, so no tolerance.
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.displacement()[k].x, b.displacement()[k].x) << what << " particle " << k;
    EXPECT_EQ(a.displacement()[k].y, b.displacement()[k].y) << what << " particle " << k;
    EXPECT_EQ(a.velocity()[k].x, b.velocity()[k].x) << what << " particle " << k;
    EXPECT_EQ(a.velocity()[k].y, b.velocity()[k].y) << what << " particle " << k;
    EXPECT_EQ(a.vp_strain()[k].xx, b.vp_strain()[k].xx) << what << " particle " << k;
    EXPECT_EQ(a.vp_strain()[k].xy, b.vp_strain()[k].xy) << what << " particle " << k;
    EXPECT_EQ(a.stress()[k].yy, b.stress()[k].yy) << what << " particle " << k;
    EXPECT_EQ(a.plastic()[k], b.plastic()[k]) << what << " particle " << k;
  }
  EXPECT_EQ(a.bonds().alive, b.bonds().alive) << what;
  EXPECT_EQ(a.bonds().n, b.bonds().n) << what;
}

// Runs `before` on a model, saves it, loads the state into a freshly built model, then
// runs `after` on both and compares; also checks that saving the loaded model gives the
// same bytes (nothing lost or reordered in the round trip).
void round_trip(const std::function<void(SolidModel&)>& before, const std::function<void(SolidModel&)>& after,
                const std::function<void(SolidModel&)>& fresh_setup, const std::string& what) {
  auto a = make_bar();
  before(*a);
  StateWriter w;
  a->save_state(w);
  auto b = make_bar();
  fresh_setup(*b);  // what SolidPhysics::setup does before the driver calls load_state
  StateReader r(w.data(), what);
  b->load_state(r);
  EXPECT_TRUE(r.at_end()) << what << ": " << r.remaining() << " bytes unread";
  StateWriter w2;
  b->save_state(w2);
  EXPECT_EQ(w.data(), w2.data()) << what << ": the loaded state saves differently";
  expect_same_state(*a, *b, what + " after load");
  after(*a);
  after(*b);
  expect_same_state(*a, *b, what + " after the continued steps");
}

TEST(SolidCheckpoint, ViscoplasticWithBrokenBondsContinuesBitwise) {
  const auto setup = [](SolidModel& m) {
    load_top(m);
    m.prepare_static();
    m.solve_static();
  };
  const auto before = [&](SolidModel& m) {
    setup(m);
    for (int s = 0; s < 5; ++s) m.viscoplastic_step(0.05);
    // Break two bonds of a middle particle (as fracture would), then re-factorise.
    const std::size_t k = 6 * kNx + 2;
    m.bonds().break_bond(m.bonds().offset[k]);
    m.bonds().break_bond(m.bonds().offset[k] + 1);
    m.bonds().update_number_density();
    m.prepare_static();
    m.viscoplastic_step(0.05);
    m.update_stress();
  };
  const auto after = [](SolidModel& m) {
    for (int s = 0; s < 5; ++s) m.viscoplastic_step(0.05);
    m.update_stress();
  };
  round_trip(before, after, setup, "viscoplastic");
  // The case must actually exercise the state: the bar flows (ε_vp != 0) and bonds broke.
  auto m = make_bar();
  before(*m);
  EXPECT_GT(m->vp_strain()[(kNy - 2) * kNx + 2].yy, 0.0);  // 30 > sigma_Y = 20: plastic flow
  EXPECT_EQ(m->bonds().alive_count() + 4, m->bonds().bond_count());  // 2 bonds, each with its mate
}

TEST(SolidCheckpoint, NewmarkContinuesBitwise) {
  // The restored model has not factorised the Newmark matrix (SolidPhysics does that at
  // its first step); load_state must rebuild it without recomputing the acceleration.
  const auto before = [](SolidModel& m) {
    load_top(m);
    m.prepare_newmark(1e-3);
    for (int s = 0; s < 7; ++s) m.newmark_step();
  };
  const auto after = [](SolidModel& m) {
    for (int s = 0; s < 7; ++s) m.newmark_step();
    m.update_stress();
  };
  round_trip(before, after, [](SolidModel&) {}, "newmark");
}

TEST(SolidCheckpoint, ExplicitContinuesBitwise) {
  const auto before = [](SolidModel& m) {
    load_top(m);
    m.prepare_explicit();
    const double dt = 0.5 * m.critical_dt();
    for (int s = 0; s < 9; ++s) m.explicit_step(dt);
  };
  const auto after = [](SolidModel& m) {
    const double dt = 0.5 * m.critical_dt();
    for (int s = 0; s < 9; ++s) m.explicit_step(dt);
    m.update_stress();
  };
  round_trip(before, after, [](SolidModel& m) { load_top(m); m.prepare_explicit(); }, "explicit");
  auto m = make_bar();
  before(*m);
  EXPECT_GT(m->kinetic_energy(), 0.0);  // the velocities saved are not trivially zero
}

TEST(SolidCheckpoint, ForeignOrTruncatedStateThrows) {
  auto a = make_bar();
  load_top(*a);
  a->prepare_static();
  a->solve_static();
  StateWriter w;
  a->save_state(w);
  const std::string& d = w.data();
  auto b = make_bar();
  StateReader cut(std::string_view(d).substr(0, d.size() / 2), "truncated");
  EXPECT_THROW(b->load_state(cut), CheckpointError);
  // A solid of another size (one row fewer).
  const auto p = test::lattice(kNx, kNy - 1, kL0);
  const std::size_t n = p.size();
  SolidModel small(test::lattice_bonds(p, kL0, 3.0), std::vector<Lame>(n, lame_constants(1e4, 0.0, Plane::stress)),
                   std::vector<double>(n, 1.0), std::vector<ViscoPlastic>(n), Plane::stress,
                   std::vector<double>(n, 0.0));
  StateReader r(d, "foreign");
  EXPECT_THROW(small.load_state(r), CheckpointError);
}

}  // namespace
}  // namespace mpsfsi
