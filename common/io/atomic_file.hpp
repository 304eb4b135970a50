// Atomic file output: a file either keeps its old content or has the complete
// new content, never a half-written mix, even if the run is killed or the disk
// fills up. Every output file of a run (VTK frames, .pvd, probe CSVs,
// summary.json, scene.used.yaml) goes through here.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mpsfsi {

// An output file could not be written. what() names the path, the system's
// reason (errno text) and a fix, e.g.
//   "cannot write 'out/x.vtu': No space left on device; free disk space or choose another --out"
class IoError : public std::runtime_error {
 public:
  // action: "write", "create directory", "rename onto", ...; err: an errno value
  // (0 = no system error, then `reason` is used alone).
  IoError(const std::filesystem::path& path, const std::string& action, int err,
          const std::string& reason = "");

  const std::filesystem::path& path() const { return path_; }
  int error_number() const { return errno_; }

  // The fix we suggest for errno value err at path (also used in what()).
  static std::string fix_for(int err, const std::filesystem::path& path);

 private:
  std::filesystem::path path_;
  int errno_ = 0;
};

// Writes content to `file` atomically: to a temporary file in the same
// directory (".NAME.tmp-PID-N"), checking every write, then fsync, close and
// rename onto `file` (and a best-effort fsync of the directory). On any failure
// the temporary is removed, `file` is left as it was, and IoError is thrown.
// The directory must exist (see ensure_directory); it is not created here.
void write_file_atomic(const std::filesystem::path& file, std::string_view content);

// The same for files that a library writes by name (e.g. a VTK writer given a
// file name): `writer` is called with the temporary path and must create it
// completely (throw, or leave no file, on failure). The temporary is then
// fsynced and renamed onto `file`; on any failure it is removed and IoError is
// thrown (an exception from `writer` that is not IoError becomes IoError too).
void write_file_atomic_with(const std::filesystem::path& file,
                            const std::function<void(const std::filesystem::path& tmp)>& writer);

// Creates `dir` and its parents if missing; IoError if that fails or if `dir`
// exists and is not a directory.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace mpsfsi
