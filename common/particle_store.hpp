// ParticleStore: the structure-of-arrays home of every particle field.
//
// Fields are registered by name and type and looked up once as spans; hot
// loops touch only spans. Writers (VTK, checkpoints) iterate the registry, so a
// new field is written without new IO code. Spans stay valid until resize():
// permute() reorders in place and keeps every span valid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/vec.hpp"

namespace mpsfsi {

// Particle kinds (design.md, "Kinds"). Stored as one byte per particle.
enum class Kind : std::uint8_t {
  fluid = 0,  // moves with the MPS fluid
  wall = 1,   // fixed or prescribed; takes part in the pressure Poisson equation
  dummy = 2,  // behind walls; counts only in the number density
  solid = 3,  // elastic or visco-plastic structure; a wetted one is also a wall
};
inline constexpr int kKindCount = 4;
std::string_view kind_name(Kind k);
// Parses "fluid", "wall", "dummy", "solid"; returns false for anything else.
bool parse_kind(std::string_view s, Kind& out);

enum class FieldType : std::uint8_t { f64, vec2, i32, u8 };

template <class T> struct FieldTypeOf;
template <> struct FieldTypeOf<double> { static constexpr FieldType value = FieldType::f64; };
template <> struct FieldTypeOf<Vec2> { static constexpr FieldType value = FieldType::vec2; };
template <> struct FieldTypeOf<std::int32_t> { static constexpr FieldType value = FieldType::i32; };
template <> struct FieldTypeOf<std::uint8_t> { static constexpr FieldType value = FieldType::u8; };

std::string_view field_type_name(FieldType t);
// Number of scalar components (Vec2: 2) and bytes per particle.
int field_components(FieldType t);
std::size_t field_bytes(FieldType t);

// Thrown for programming errors in field access (a missing field, a wrong type).
struct FieldError : std::logic_error {
  using std::logic_error::logic_error;
};

struct FieldInfo {
  std::string name;
  FieldType type;
  const void* data;  // size() * field_bytes(type) bytes
};

class ParticleStore {
 public:
  // Built-in fields, always present: "position" (Vec2, m), "kind" (u8, Kind),
  // "id" (i32: the particle's index at creation; survives permute()).
  explicit ParticleStore(std::size_t n = 0);
  ParticleStore(const ParticleStore&) = delete;
  ParticleStore& operator=(const ParticleStore&) = delete;
  ParticleStore(ParticleStore&&) = default;
  ParticleStore& operator=(ParticleStore&&) = default;

  std::size_t size() const { return size_; }

  // Resizes every field; new entries get the field's initial value, new ids
  // continue from the largest id so far. Invalidates spans.
  void resize(std::size_t n);

  // Registers a field (idempotent for the same name and type; a different type
  // throws FieldError) and returns its span.
  template <class T>
  std::span<T> add_field(const std::string& name, T init = T{}) {
    Field& f = add_raw(name, FieldTypeOf<T>::value, &init);
    return {reinterpret_cast<T*>(f.bytes.data()), size_};
  }

  template <class T>
  std::span<T> field(std::string_view name) {
    Field& f = find(name, FieldTypeOf<T>::value);
    return {reinterpret_cast<T*>(f.bytes.data()), size_};
  }
  template <class T>
  std::span<const T> field(std::string_view name) const {
    const Field& f = const_cast<ParticleStore*>(this)->find(name, FieldTypeOf<T>::value);
    return {reinterpret_cast<const T*>(f.bytes.data()), size_};
  }

  bool has_field(std::string_view name) const;
  // Fields in registration order.
  std::vector<FieldInfo> fields() const;

  std::span<Vec2> position() { return field<Vec2>("position"); }
  std::span<const Vec2> position() const { return field<Vec2>("position"); }
  std::span<Kind> kind();
  std::span<const Kind> kind() const;
  std::span<const std::int32_t> id() const { return field<std::int32_t>("id"); }

  std::size_t count(Kind k) const;

  // Reorders every field so that new index i holds old index new_to_old[i].
  // new_to_old must be a permutation of 0..size()-1 (checked). Spans stay valid.
  void permute(std::span<const std::uint32_t> new_to_old);

 private:
  struct Field {
    std::string name;
    FieldType type;
    std::vector<std::byte> init;   // one element: the initial value
    std::vector<std::byte> bytes;  // size_ elements, 8-byte aligned storage
  };
  Field& add_raw(const std::string& name, FieldType type, const void* init);
  Field& find(std::string_view name, FieldType type);
  void resize_field(Field& f, std::size_t n);

  std::size_t size_ = 0;
  std::int32_t next_id_ = 0;
  std::vector<std::unique_ptr<Field>> fields_;
  std::vector<std::byte> scratch_;
};

}  // namespace mpsfsi
