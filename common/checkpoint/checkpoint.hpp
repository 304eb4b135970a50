// Checkpoints: the complete state of a run, so that `mpsfsi run --restart DIR`
// continues it and gives results bitwise identical to an uninterrupted run.
//
// File format (version kCheckpointVersion), all little-endian on the machines
// we build for (the header records the byte order; a foreign one is refused):
//   magic "MPSFSICK" (8 bytes), u32 version, u32 byte-order mark 0x01020304,
//   u64 payload size, u64 FNV-1a-64 checksum of the payload, payload.
// The payload is a StateWriter stream: scene name, time, step, Kahan carry,
// next frame time, frame counter, the .pvd frame list, the checkpoint
// schedule, every ParticleStore field (name, type, raw bytes), the probe log
// (ProbeLog::save) and one blob per physics module (Physics::save_state).
//
// Files in DIR/checkpoint/: state.ckpt (the latest) and state.prev.ckpt (the
// one before). A new checkpoint is written to a temporary file, fsynced, then
// state.ckpt is renamed to state.prev.ckpt and the temporary onto state.ckpt:
// a run killed at any moment leaves at least one complete checkpoint, and
// read_latest_checkpoint() falls back to the previous one if the latest is
// missing or fails its checksum. blowup.ckpt holds the state at a blow-up,
// for diagnosis (not for restarting: it holds the non-finite values).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/checkpoint/state_stream.hpp"
#include "common/particle_store.hpp"

namespace mpsfsi {

inline constexpr std::uint32_t kCheckpointVersion = 1;

struct CheckpointField {
  std::string name;
  FieldType type = FieldType::f64;
  std::string bytes;  // size * field_bytes(type)
};

struct CheckpointData {
  std::string scene;                // scene name
  double time = 0.0;                // s
  std::int64_t step = 0;
  double time_carry = 0.0;          // Kahan compensation of the time sum
  double next_frame = 0.0;          // s, next VTK frame
  std::int32_t frames = 0;          // frames written so far
  std::vector<std::pair<double, std::string>> pvd;  // the .pvd series so far
  double checkpoint_every = 0.0;    // s of physical time (0: none)
  double next_checkpoint = 0.0;     // s
  std::uint64_t particles = 0;
  std::vector<CheckpointField> fields;
  std::string probes;               // ProbeLog::save
  std::vector<std::pair<std::string, std::string>> modules;  // name, Physics::save_state blob
};

// Copies every field of the store (registration order).
std::vector<CheckpointField> capture_fields(const ParticleStore& store);
// Overwrites the store's fields with the checkpoint's: the store must have the
// same particle count and every checkpointed field with the same type, and
// the checkpoint every field of the store. Throws CheckpointError naming the
// difference.
void restore_fields(const std::vector<CheckpointField>& fields, std::uint64_t particles, ParticleStore& store);

// The file bytes (header + payload) and back. decode throws CheckpointError for
// a wrong magic, version, byte order, size or checksum; `what` names the source.
std::string encode_checkpoint(const CheckpointData& data);
CheckpointData decode_checkpoint(std::string_view bytes, const std::string& what);

// FNV-1a 64-bit hash (the checksum).
std::uint64_t fnv1a64(std::string_view bytes);

// DIR/checkpoint/state.ckpt and friends.
std::filesystem::path checkpoint_dir(const std::filesystem::path& out_dir);
std::filesystem::path latest_checkpoint_file(const std::filesystem::path& out_dir);
std::filesystem::path previous_checkpoint_file(const std::filesystem::path& out_dir);
std::filesystem::path blowup_checkpoint_file(const std::filesystem::path& out_dir);

// Writes a new latest checkpoint, keeping the current one as the previous
// (see above). Throws IoError.
void write_checkpoint(const std::filesystem::path& out_dir, const CheckpointData& data);
// Writes `file` atomically (blowup.ckpt). Throws IoError.
void write_checkpoint_file(const std::filesystem::path& file, const CheckpointData& data);
// Reads one file. Throws CheckpointError (missing, unreadable, corrupt).
CheckpointData read_checkpoint_file(const std::filesystem::path& file);
// The latest valid checkpoint of a run directory: state.ckpt, or
// state.prev.ckpt when that one is missing or corrupt. `used` gets the file
// read. Throws CheckpointError saying why neither could be read.
CheckpointData read_latest_checkpoint(const std::filesystem::path& out_dir, std::filesystem::path* used = nullptr);

}  // namespace mpsfsi
