#include "common/particle_store.hpp"

#include <algorithm>
#include <cstring>

namespace mpsfsi {

std::string_view kind_name(Kind k) {
  switch (k) {
    case Kind::fluid: return "fluid";
    case Kind::wall: return "wall";
    case Kind::dummy: return "dummy";
    case Kind::solid: return "solid";
  }
  return "unknown";
}

bool parse_kind(std::string_view s, Kind& out) {
  for (int k = 0; k < kKindCount; ++k) {
    if (s == kind_name(static_cast<Kind>(k))) {
      out = static_cast<Kind>(k);
      return true;
    }
  }
  return false;
}

std::string_view field_type_name(FieldType t) {
  switch (t) {
    case FieldType::f64: return "f64";
    case FieldType::vec2: return "vec2";
    case FieldType::i32: return "i32";
    case FieldType::u8: return "u8";
  }
  return "unknown";
}

int field_components(FieldType t) { return t == FieldType::vec2 ? 2 : 1; }

std::size_t field_bytes(FieldType t) {
  switch (t) {
    case FieldType::f64: return sizeof(double);
    case FieldType::vec2: return sizeof(Vec2);
    case FieldType::i32: return sizeof(std::int32_t);
    case FieldType::u8: return sizeof(std::uint8_t);
  }
  return 0;
}

ParticleStore::ParticleStore(std::size_t n) {
  add_field<Vec2>("position");
  add_field<std::uint8_t>("kind", static_cast<std::uint8_t>(Kind::fluid));
  add_field<std::int32_t>("id");
  resize(n);
}

void ParticleStore::resize_field(Field& f, std::size_t n) {
  const std::size_t b = field_bytes(f.type);
  const std::size_t old = f.bytes.size() / b;
  f.bytes.resize(n * b);
  for (std::size_t i = old; i < n; ++i) std::memcpy(f.bytes.data() + i * b, f.init.data(), b);
}

void ParticleStore::resize(std::size_t n) {
  const std::size_t old = size_;
  for (auto& f : fields_) resize_field(*f, n);
  size_ = n;
  auto ids = field<std::int32_t>("id");
  for (std::size_t i = old; i < n; ++i) ids[i] = next_id_++;
}

ParticleStore::Field& ParticleStore::add_raw(const std::string& name, FieldType type,
                                             const void* init) {
  for (auto& f : fields_) {
    if (f->name == name) {
      if (f->type != type)
        throw FieldError("field '" + name + "' is registered as " +
                         std::string(field_type_name(f->type)) + ", requested as " +
                         std::string(field_type_name(type)));
      return *f;
    }
  }
  auto f = std::make_unique<Field>();
  f->name = name;
  f->type = type;
  f->init.resize(field_bytes(type));
  std::memcpy(f->init.data(), init, field_bytes(type));
  resize_field(*f, size_);
  fields_.push_back(std::move(f));
  return *fields_.back();
}

ParticleStore::Field& ParticleStore::find(std::string_view name, FieldType type) {
  for (auto& f : fields_) {
    if (f->name == name) {
      if (f->type != type)
        throw FieldError("field '" + std::string(name) + "' has type " +
                         std::string(field_type_name(f->type)) + ", not " +
                         std::string(field_type_name(type)));
      return *f;
    }
  }
  throw FieldError("no particle field named '" + std::string(name) + "'");
}

bool ParticleStore::has_field(std::string_view name) const {
  return std::any_of(fields_.begin(), fields_.end(),
                     [&](const auto& f) { return f->name == name; });
}

std::vector<FieldInfo> ParticleStore::fields() const {
  std::vector<FieldInfo> out;
  out.reserve(fields_.size());
  for (const auto& f : fields_) out.push_back({f->name, f->type, f->bytes.data()});
  return out;
}

std::span<Kind> ParticleStore::kind() {
  auto k = field<std::uint8_t>("kind");
  return {reinterpret_cast<Kind*>(k.data()), k.size()};
}

std::span<const Kind> ParticleStore::kind() const {
  auto k = field<std::uint8_t>("kind");
  return {reinterpret_cast<const Kind*>(k.data()), k.size()};
}

std::size_t ParticleStore::count(Kind k) const {
  auto ks = kind();
  return static_cast<std::size_t>(std::count(ks.begin(), ks.end(), k));
}

void ParticleStore::permute(std::span<const std::uint32_t> new_to_old) {
  if (new_to_old.size() != size_)
    throw FieldError("permute: permutation has " + std::to_string(new_to_old.size()) +
                     " entries for " + std::to_string(size_) + " particles");
  std::vector<char> seen(size_, 0);
  for (std::uint32_t o : new_to_old) {
    if (o >= size_ || seen[o]) throw FieldError("permute: argument is not a permutation");
    seen[o] = 1;
  }
  for (auto& f : fields_) {
    const std::size_t b = field_bytes(f->type);
    scratch_.resize(f->bytes.size());
    const std::byte* src = f->bytes.data();
    std::byte* dst = scratch_.data();
    const auto n = static_cast<std::ptrdiff_t>(size_);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      std::memcpy(dst + i * b, src + static_cast<std::size_t>(new_to_old[i]) * b, b);
    std::memcpy(f->bytes.data(), scratch_.data(), f->bytes.size());
  }
}

}  // namespace mpsfsi
