// PhaseTimers: wall time accumulated per named phase (summary.json, benchmarks).
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mpsfsi {

class PhaseTimers {
 public:
  void add(std::string_view phase, double seconds) {
    for (auto& [n, s] : entries_)
      if (n == phase) { s += seconds; return; }
    entries_.emplace_back(std::string(phase), seconds);
  }
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }
  double get(std::string_view phase) const {
    for (const auto& [n, s] : entries_)
      if (n == phase) return s;
    return 0.0;
  }

  // RAII: adds the scope's wall time to `phase`.
  class Scope {
   public:
    Scope(PhaseTimers& t, std::string_view phase)
        : t_(t), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      t_.add(phase_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimers& t_;
    std::string_view phase_;
    std::chrono::steady_clock::time_point start_;
  };
  Scope scope(std::string_view phase) { return Scope(*this, phase); }

 private:
  std::vector<std::pair<std::string, double>> entries_;
};

}  // namespace mpsfsi
