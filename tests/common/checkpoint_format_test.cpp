// The checkpoint file format (common/checkpoint): round trip, checksum, and
// refusal of corrupt, truncated and foreign files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <string>
#include <vector>

#include "common/checkpoint/checkpoint.hpp"
#include "common/checkpoint/state_stream.hpp"

namespace mpsfsi {
namespace {

TEST(CheckpointFormat, Fnv1a64MatchesThePublishedTestVectors) {
  // Reference values of the FNV-1a 64-bit hash (Fowler, Noll, Vo; the offset
  // basis is the hash of the empty string). Exact: integer arithmetic.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

CheckpointData sample_data() {
  ParticleStore s(3);
  auto p = s.position();
  p[0] = {0.1, 0.2};
  p[1] = {1.0 / 3.0, -2.5};
  p[2] = {1e-300, 7.0};
  auto h = s.add_field<double>("heat", 0.5);
  h[1] = -0.0;
  s.add_field<std::uint8_t>("flag", 7);
  CheckpointData d;
  d.scene = "demo";
  d.time = 0.1 + 0.2;  // not exactly 0.3: the bits must survive
  d.step = 123456789012;
  d.time_carry = -2.7755575615628914e-17;
  d.next_frame = 0.4;
  d.frames = 4;
  d.pvd = {{0.0, "vtk/demo_000000.vtu"}, {0.3, "vtk/demo_000001.vtu"}};
  d.checkpoint_every = 0.05;
  d.next_checkpoint = 0.35;
  d.particles = s.size();
  d.fields = capture_fields(s);
  d.probes = std::string("time,x\n0,1\n\0tail", 17);
  d.modules = {{"fluid", std::string(5, '\xff')}, {"solid", ""}};
  return d;
}

TEST(CheckpointFormat, RoundTripKeepsEveryBit) {
  const CheckpointData d = sample_data();
  const std::string bytes = encode_checkpoint(d);
  const CheckpointData e = decode_checkpoint(bytes, "test");
  EXPECT_EQ(e.scene, d.scene);
  // Bitwise comparisons: a checkpoint must not round any value.
  EXPECT_EQ(std::memcmp(&e.time, &d.time, sizeof d.time), 0);
  EXPECT_EQ(std::memcmp(&e.time_carry, &d.time_carry, sizeof d.time_carry), 0);
  EXPECT_EQ(e.step, d.step);
  EXPECT_EQ(e.frames, d.frames);
  EXPECT_EQ(e.pvd, d.pvd);
  EXPECT_EQ(e.next_checkpoint, d.next_checkpoint);
  ASSERT_EQ(e.fields.size(), d.fields.size());
  for (std::size_t i = 0; i < d.fields.size(); ++i) {
    EXPECT_EQ(e.fields[i].name, d.fields[i].name);
    EXPECT_EQ(e.fields[i].type, d.fields[i].type);
    EXPECT_EQ(e.fields[i].bytes, d.fields[i].bytes);
  }
  EXPECT_EQ(e.probes, d.probes);
  EXPECT_EQ(e.modules, d.modules);
  // Restoring into a store with the same fields gives the same bytes.
  ParticleStore s(3);
  s.add_field<double>("heat");
  s.add_field<std::uint8_t>("flag");
  restore_fields(e.fields, e.particles, s);
  EXPECT_EQ(capture_fields(s)[0].bytes, d.fields[0].bytes);
  EXPECT_EQ(s.field<double>("heat")[0], 0.5);
  EXPECT_TRUE(std::signbit(s.field<double>("heat")[1]));  // -0.0 kept
}

TEST(CheckpointFormat, RefusesCorruptTruncatedAndForeignFiles) {
  const std::string bytes = encode_checkpoint(sample_data());
  auto message = [](const std::string& b) {
    try {
      decode_checkpoint(b, "f");
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string flipped = bytes;
  flipped[flipped.size() - 3] ^= 0x10;
  EXPECT_NE(message(flipped).find("checksum"), std::string::npos);
  EXPECT_NE(message(bytes.substr(0, bytes.size() - 1)).find("truncated"), std::string::npos);
  EXPECT_NE(message(bytes.substr(0, 10)).find("not an mpsfsi checkpoint"), std::string::npos);
  EXPECT_NE(message("hello world, this is not a checkpoint at all").find("not an mpsfsi"), std::string::npos);
  std::string v2 = bytes;
  v2[8] = 2;  // the version field follows the 8-byte magic
  EXPECT_NE(message(v2).find("version 2"), std::string::npos);
}

TEST(CheckpointFormat, RestoreRefusesAStoreThatDoesNotFit) {
  const CheckpointData d = sample_data();
  ParticleStore fewer(2);
  EXPECT_THROW(restore_fields(d.fields, d.particles, fewer), CheckpointError);
  ParticleStore missing(3);  // no "heat", no "flag"
  EXPECT_THROW(restore_fields(d.fields, d.particles, missing), CheckpointError);
  ParticleStore extra(3);
  extra.add_field<double>("heat");
  extra.add_field<std::uint8_t>("flag");
  extra.add_field<double>("pressure");
  EXPECT_THROW(restore_fields(d.fields, d.particles, extra), CheckpointError);
  ParticleStore retyped(3);
  retyped.add_field<std::int32_t>("heat");
  retyped.add_field<std::uint8_t>("flag");
  EXPECT_THROW(restore_fields(d.fields, d.particles, retyped), CheckpointError);
}

TEST(StateStream, ReadsBackInOrderAndRefusesToReadPastTheEnd) {
  StateWriter w;
  w.put(std::int64_t{42});
  w.put_string("abc");
  w.put_vector(std::vector<double>{1.5, -2.0});
  StateReader r(w.data(), "s");
  EXPECT_EQ(r.get<std::int64_t>(), 42);
  EXPECT_EQ(r.get_string(), "abc");
  std::vector<double> v;
  r.get_vector(v);
  EXPECT_EQ(v, (std::vector<double>{1.5, -2.0}));
  EXPECT_TRUE(r.at_end());
  EXPECT_THROW(r.get<double>(), CheckpointError);
  // A length prefix larger than the data is refused before any allocation.
  StateWriter bad;
  bad.put<std::uint64_t>(1ull << 60);
  StateReader rb(bad.data(), "bad");
  EXPECT_THROW(rb.get_vector(v), CheckpointError);
  StateReader rs(bad.data(), "bad");
  EXPECT_THROW(rs.get_string(), CheckpointError);
}

}  // namespace
}  // namespace mpsfsi
