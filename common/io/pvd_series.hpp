// PvdSeries: a ParaView time series (.pvd) that lists the .vtu frames of a run.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mpsfsi {

class PvdSeries {
 public:
  // The series file, e.g. out/dam.pvd. Nothing is written until add().
  explicit PvdSeries(std::filesystem::path pvd_file);

  // Appends a frame: `relative_vtu_path` is relative to the .pvd's directory
  // (e.g. "vtk/dam_000012.vtu"). Rewrites the whole .pvd atomically after each
  // add, so a run killed at any moment leaves a valid series of the frames
  // written so far. Times are written with full precision (round trip).
  // Throws IoError if the file cannot be written.
  void add(double time, const std::string& relative_vtu_path);

  const std::filesystem::path& file() const { return file_; }
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }

  // The .pvd text for the frames so far (what add() writes).
  std::string text() const;

 private:
  std::filesystem::path file_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace mpsfsi
