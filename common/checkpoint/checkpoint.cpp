#include "common/checkpoint/checkpoint.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/io/atomic_file.hpp"

namespace mpsfsi {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'M', 'P', 'S', 'F', 'S', 'I', 'C', 'K'};
constexpr std::uint32_t kByteOrder = 0x01020304u;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;

void* field_data(ParticleStore& s, const std::string& name, FieldType t) {
  switch (t) {
    case FieldType::f64: return s.field<double>(name).data();
    case FieldType::vec2: return s.field<Vec2>(name).data();
    case FieldType::i32: return s.field<std::int32_t>(name).data();
    case FieldType::u8: return s.field<std::uint8_t>(name).data();
  }
  return nullptr;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::vector<CheckpointField> capture_fields(const ParticleStore& store) {
  std::vector<CheckpointField> out;
  for (const FieldInfo& f : store.fields()) {
    CheckpointField c;
    c.name = f.name;
    c.type = f.type;
    c.bytes.assign(static_cast<const char*>(f.data), store.size() * field_bytes(f.type));
    out.push_back(std::move(c));
  }
  return out;
}

void restore_fields(const std::vector<CheckpointField>& fields, std::uint64_t particles, ParticleStore& store) {
  if (particles != store.size())
    throw CheckpointError("the checkpoint holds " + std::to_string(particles) + " particles but the scene builds " +
                          std::to_string(store.size()) + "; restart with the scene the run was started with");
  for (const FieldInfo& f : store.fields()) {
    bool found = false;
    for (const auto& c : fields) found = found || c.name == f.name;
    if (!found)
      throw CheckpointError("the checkpoint has no particle field '" + f.name +
                            "' that this run registers; restart with the same scene and program version");
  }
  for (const auto& c : fields) {
    if (!store.has_field(c.name))
      throw CheckpointError("the checkpoint has a particle field '" + c.name +
                            "' that this run does not register; restart with the same scene and program version");
    const std::size_t n = static_cast<std::size_t>(particles) * field_bytes(c.type);
    if (c.bytes.size() != n) throw CheckpointError("field '" + c.name + "' has the wrong size in the checkpoint");
    void* dst = nullptr;
    try {
      dst = field_data(store, c.name, c.type);
    } catch (const FieldError&) {
      throw CheckpointError("field '" + c.name + "' is " + std::string(field_type_name(c.type)) +
                            " in the checkpoint but has another type in this run");
    }
    if (n > 0) std::memcpy(dst, c.bytes.data(), n);
  }
}

std::string encode_checkpoint(const CheckpointData& d) {
  StateWriter w;
  w.put_string(d.scene);
  w.put(d.time);
  w.put(d.step);
  w.put(d.time_carry);
  w.put(d.next_frame);
  w.put(d.frames);
  w.put<std::uint64_t>(d.pvd.size());
  for (const auto& [t, p] : d.pvd) {
    w.put(t);
    w.put_string(p);
  }
  w.put(d.checkpoint_every);
  w.put(d.next_checkpoint);
  w.put(d.particles);
  w.put<std::uint64_t>(d.fields.size());
  for (const auto& f : d.fields) {
    w.put_string(f.name);
    w.put(static_cast<std::uint8_t>(f.type));
    w.put_string(f.bytes);
  }
  w.put_string(d.probes);
  w.put<std::uint64_t>(d.modules.size());
  for (const auto& [name, blob] : d.modules) {
    w.put_string(name);
    w.put_string(blob);
  }
  const std::string& payload = w.data();
  StateWriter h;
  h.put_bytes(kMagic, sizeof kMagic);
  h.put(kCheckpointVersion);
  h.put(kByteOrder);
  h.put<std::uint64_t>(payload.size());
  h.put(fnv1a64(payload));
  std::string out = h.take();
  out += payload;
  return out;
}

CheckpointData decode_checkpoint(std::string_view bytes, const std::string& what) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(what + ": not an mpsfsi checkpoint (bad magic or too short)");
  StateReader h(bytes.substr(8, kHeaderBytes - 8), what);
  const auto version = h.get<std::uint32_t>();
  const auto order = h.get<std::uint32_t>();
  const auto size = h.get<std::uint64_t>();
  const auto sum = h.get<std::uint64_t>();
  if (order != kByteOrder) throw CheckpointError(what + ": written on a machine with another byte order");
  if (version != kCheckpointVersion)
    throw CheckpointError(what + ": checkpoint version " + std::to_string(version) + ", this program reads version " +
                          std::to_string(kCheckpointVersion) + "; restart with the program that wrote it");
  const std::string_view payload = bytes.substr(kHeaderBytes);
  if (payload.size() != size)
    throw CheckpointError(what + ": truncated (" + std::to_string(payload.size()) + " of " + std::to_string(size) +
                          " payload bytes)");
  if (fnv1a64(payload) != sum) throw CheckpointError(what + ": checksum mismatch (the file is corrupt)");

  StateReader r(payload, what);
  CheckpointData d;
  d.scene = r.get_string();
  r.get(d.time);
  r.get(d.step);
  r.get(d.time_carry);
  r.get(d.next_frame);
  r.get(d.frames);
  const auto np = r.get<std::uint64_t>();
  if (np > r.remaining()) r.fail("bad frame count");
  for (std::uint64_t i = 0; i < np; ++i) {
    const double t = r.get<double>();
    d.pvd.emplace_back(t, r.get_string());
  }
  r.get(d.checkpoint_every);
  r.get(d.next_checkpoint);
  r.get(d.particles);
  const auto nf = r.get<std::uint64_t>();
  if (nf > r.remaining()) r.fail("bad field count");
  for (std::uint64_t i = 0; i < nf; ++i) {
    CheckpointField f;
    f.name = r.get_string();
    const auto t = r.get<std::uint8_t>();
    if (t > static_cast<std::uint8_t>(FieldType::u8)) r.fail("unknown field type");
    f.type = static_cast<FieldType>(t);
    f.bytes = r.get_string();
    d.fields.push_back(std::move(f));
  }
  d.probes = r.get_string();
  const auto nm = r.get<std::uint64_t>();
  if (nm > r.remaining()) r.fail("bad module count");
  for (std::uint64_t i = 0; i < nm; ++i) {
    std::string name = r.get_string();
    d.modules.emplace_back(std::move(name), r.get_string());
  }
  r.expect_end();
  return d;
}

fs::path checkpoint_dir(const fs::path& out_dir) { return out_dir / "checkpoint"; }
fs::path latest_checkpoint_file(const fs::path& out_dir) { return checkpoint_dir(out_dir) / "state.ckpt"; }
fs::path previous_checkpoint_file(const fs::path& out_dir) { return checkpoint_dir(out_dir) / "state.prev.ckpt"; }
fs::path blowup_checkpoint_file(const fs::path& out_dir) { return checkpoint_dir(out_dir) / "blowup.ckpt"; }

void write_checkpoint_file(const fs::path& file, const CheckpointData& data) {
  ensure_directory(file.parent_path());
  write_file_atomic(file, encode_checkpoint(data));
}

void write_checkpoint(const fs::path& out_dir, const CheckpointData& data) {
  const fs::path latest = latest_checkpoint_file(out_dir), prev = previous_checkpoint_file(out_dir);
  ensure_directory(checkpoint_dir(out_dir));
  // The new checkpoint is complete and fsynced under a temporary name before
  // the current one moves aside: at every moment one complete file exists.
  const std::string bytes = encode_checkpoint(data);
  const fs::path staged = checkpoint_dir(out_dir) / "state.next.ckpt";
  write_file_atomic(staged, bytes);
  std::error_code ec;
  if (fs::exists(latest, ec)) {
    if (std::rename(latest.c_str(), prev.c_str()) != 0) throw IoError(prev, "rename the last checkpoint onto", errno);
  }
  if (std::rename(staged.c_str(), latest.c_str()) != 0) throw IoError(latest, "rename a finished checkpoint onto", errno);
}

CheckpointData read_checkpoint_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError("cannot read checkpoint '" + file.string() + "': " +
                                 std::error_code(errno, std::generic_category()).message());
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw CheckpointError("cannot read checkpoint '" + file.string() + "'");
  return decode_checkpoint(s.str(), "checkpoint '" + file.string() + "'");
}

CheckpointData read_latest_checkpoint(const fs::path& out_dir, fs::path* used) {
  std::string why;
  const fs::path staged = checkpoint_dir(out_dir) / "state.next.ckpt";
  // state.next.ckpt is complete whenever it exists (written atomically): a kill
  // between its write and the renames leaves it. Of the valid files, the one
  // furthest into the run wins.
  bool have = false;
  CheckpointData best;
  for (const fs::path& f : {latest_checkpoint_file(out_dir), staged, previous_checkpoint_file(out_dir)}) {
    std::error_code ec;
    if (!fs::exists(f, ec)) {
      why += "\n  " + f.string() + ": missing";
      continue;
    }
    try {
      CheckpointData d = read_checkpoint_file(f);
      if (!have || d.step > best.step) {
        best = std::move(d);
        have = true;
        if (used) *used = f;
      }
    } catch (const CheckpointError& e) {
      why += "\n  " + std::string(e.what());
    }
  }
  if (have) return best;
  throw CheckpointError("no usable checkpoint in '" + out_dir.string() + "':" + why +
                        "\n  (was the run started with a --checkpoint-every shorter than its time.end? checkpoints "
                        "are written only before the end)");
}

}  // namespace mpsfsi
