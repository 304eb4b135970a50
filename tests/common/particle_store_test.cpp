#include "common/particle_store.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace mpsfsi {
namespace {

TEST(ParticleStore, BuiltinFieldsAndKinds) {
  ParticleStore s(4);
  EXPECT_EQ(s.size(), 4u);
  EXPECT_TRUE(s.has_field("position"));
  EXPECT_TRUE(s.has_field("kind"));
  EXPECT_TRUE(s.has_field("id"));
  auto k = s.kind();
  k[0] = Kind::fluid; k[1] = Kind::wall; k[2] = Kind::dummy; k[3] = Kind::solid;
  // One particle of each kind: the counts are exact.
  for (int q = 0; q < kKindCount; ++q) EXPECT_EQ(s.count(static_cast<Kind>(q)), 1u);
  auto ids = s.id();
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(ids[i], static_cast<std::int32_t>(i));
  Kind parsed{};
  EXPECT_TRUE(parse_kind("dummy", parsed));
  EXPECT_EQ(parsed, Kind::dummy);
  EXPECT_FALSE(parse_kind("water", parsed));
}

TEST(ParticleStore, FieldsRegisteredByNameAndType) {
  ParticleStore s(3);
  auto p = s.add_field<double>("pressure", 1.5);
  ASSERT_EQ(p.size(), 3u);
  for (double v : p) EXPECT_EQ(v, 1.5);  // the initial value is copied exactly
  p[2] = 7.0;
  EXPECT_EQ(s.field<double>("pressure")[2], 7.0);
  // Same name, same type: the existing field, values kept.
  EXPECT_EQ(s.add_field<double>("pressure")[2], 7.0);
  EXPECT_THROW(s.add_field<Vec2>("pressure"), FieldError);
  EXPECT_THROW(s.field<std::int32_t>("pressure"), FieldError);
  EXPECT_THROW(s.field<double>("nonexistent"), FieldError);
  const auto infos = s.fields();
  ASSERT_EQ(infos.size(), 4u);  // position, kind, id, pressure in registration order
  EXPECT_EQ(infos[3].name, "pressure");
  EXPECT_EQ(infos[3].type, FieldType::f64);
}

TEST(ParticleStore, ResizeKeepsValuesAndFillsInit) {
  ParticleStore s(2);
  auto v = s.add_field<Vec2>("velocity", Vec2{1, 2});
  v[0] = {5, 6};
  s.resize(4);
  auto w = s.field<Vec2>("velocity");
  EXPECT_EQ(w[0], (Vec2{5, 6}));
  EXPECT_EQ(w[3], (Vec2{1, 2}));
  EXPECT_EQ(s.id()[3], 3);
  s.resize(1);
  s.resize(2);
  EXPECT_EQ(s.id()[1], 4);  // ids are never reused
}

TEST(ParticleStore, PermuteReordersEveryFieldAndKeepsSpans) {
  const std::size_t n = 1000;
  ParticleStore s(n);
  auto x = s.add_field<double>("x");
  auto v = s.add_field<Vec2>("v");
  auto tag = s.add_field<std::uint8_t>("tag");
  auto pos = s.position();
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<double>(i);
    v[i] = {static_cast<double>(i), -static_cast<double>(i)};
    tag[i] = static_cast<std::uint8_t>(i % 251);
    pos[i] = {0.5 * static_cast<double>(i), 0.0};
  }
  std::vector<std::uint32_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0u);
  std::reverse(perm.begin(), perm.end());
  s.permute(perm);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t o = n - 1 - i;
    EXPECT_EQ(x[i], static_cast<double>(o));  // the old span sees the new order
    EXPECT_EQ(v[i].y, -static_cast<double>(o));
    EXPECT_EQ(tag[i], static_cast<std::uint8_t>(o % 251));
    EXPECT_EQ(s.id()[i], static_cast<std::int32_t>(o));
    EXPECT_EQ(pos[i].x, 0.5 * static_cast<double>(o));
  }
  perm[0] = perm[1];
  EXPECT_THROW(s.permute(perm), FieldError);  // not a permutation
  perm.pop_back();
  EXPECT_THROW(s.permute(perm), FieldError);  // wrong length
}

}  // namespace
}  // namespace mpsfsi
