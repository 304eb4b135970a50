// StateWriter / StateReader: the little binary format of checkpoints.
//
// Values are written in the machine's byte order (a checkpoint is for the
// same build on the same kind of machine; the header records the byte order
// and the reader refuses a foreign one). Every read is bounds-checked: a
// truncated or corrupt stream throws CheckpointError, never reads past the end.
//
// Physics modules use these to save the state they keep outside the
// ParticleStore (Physics::save_state / load_state): write the values in one
// order, read them back in the same order, e.g.
//   void save_state(StateWriter& w) const override { w.put(counter_); w.put_vector(bond_strain_); }
//   void load_state(StateReader& r) override { r.get(counter_); r.get_vector(bond_strain_); }
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace mpsfsi {

// A checkpoint that cannot be read or does not fit the run.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put(const T& v) {
    put_bytes(&v, sizeof v);
  }
  void put_bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const char*>(p);
    data_.append(b, n);
  }
  void put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    put_bytes(s.data(), s.size());
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if (!v.empty()) put_bytes(v.data(), v.size() * sizeof(T));
  }
  const std::string& data() const { return data_; }
  std::string take() { return std::move(data_); }

 private:
  std::string data_;
};

class StateReader {
 public:
  // `what` names the stream in errors ("checkpoint 'x': module 'solid'").
  StateReader(std::string_view data, std::string what) : data_(data), what_(std::move(what)) {}

  template <class T>
    requires std::is_trivially_copyable_v<T>
  void get(T& v) {
    get_bytes(&v, sizeof v);
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  T get() {
    T v{};
    get(v);
    return v;
  }
  void get_bytes(void* p, std::size_t n) {
    need(n);
    if (n > 0) std::memcpy(p, data_.data() + pos_, n);
    pos_ += n;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(data_.substr(pos_, static_cast<std::size_t>(n)));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void get_vector(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (n > remaining() / sizeof(T)) fail("a vector longer than the data");
    v.resize(static_cast<std::size_t>(n));
    if (n > 0) get_bytes(v.data(), v.size() * sizeof(T));
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool at_end() const { return pos_ == data_.size(); }
  // Throws unless everything was read (a module that wrote more than it reads).
  void expect_end() const {
    if (!at_end()) fail(std::to_string(remaining()) + " bytes left unread");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError(what_ + ": " + why + " (the checkpoint is corrupt or from another version)");
  }

 private:
  void need(std::uint64_t n) const {
    if (n > remaining()) fail("truncated data");
  }
  std::string_view data_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace mpsfsi
