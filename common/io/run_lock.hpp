// RunLock: one mpsfsi run at a time writes to a run directory. Two runs into one
// --out (a restart started twice, or an --overwrite beside a running run) each
// finished with exit 0 and left a summary.json that contradicted scene.used.yaml.
#pragma once

#include <filesystem>

namespace mpsfsi {

class RunLock {
 public:
  // Creates DIR/.mpsfsi.lock if needed and takes an exclusive flock on it, held until
  // destroyed (the kernel releases it if the process dies, so a killed run leaves no
  // stale lock). held() is false if another run holds it. Throws IoError naming the
  // file if it cannot be opened.
  explicit RunLock(const std::filesystem::path& dir);
  bool held() const { return held_; }
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  static constexpr const char* kFile = ".mpsfsi.lock";

 private:
  int fd_ = -1;
  bool held_ = false;
};

}  // namespace mpsfsi
