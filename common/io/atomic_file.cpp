#include "common/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <system_error>
#include <thread>

namespace mpsfsi {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

fs::path parent_or_dot(const fs::path& file) {
  fs::path dir = file.parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

// A temporary name beside `file`, unique per process, thread and moment; the
// exclusive open below retries on a clash.
fs::path temp_name(const fs::path& file, unsigned attempt) {
  const auto now = static_cast<unsigned long long>(
      std::chrono::steady_clock::now().time_since_epoch().count());
  const auto tid = static_cast<unsigned long long>(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  char tag[64];
  std::snprintf(tag, sizeof tag, ".tmp-%ld-%llx", static_cast<long>(::getpid()),
                (now ^ (tid << 1)) + attempt);
  std::string name = ".";
  name += file.filename().string();
  name += tag;
  return parent_or_dot(file) / name;
}

// Opens a new temporary file beside `file` (O_EXCL); returns its fd.
int open_temp(const fs::path& file, fs::path& tmp) {
  for (unsigned attempt = 0;; ++attempt) {
    tmp = temp_name(file, attempt);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    const int err = errno;
    if (err == EEXIST && attempt < 100) continue;
    throw IoError(file, "write", err);
  }
}

void fsync_directory(const fs::path& file) {
  // Best effort: makes the rename durable; some file systems refuse, which is harmless.
  const int dfd = ::open(parent_or_dot(file).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

// fsync + close fd (already written), rename tmp onto file. Removes tmp and
// throws IoError on failure.
void commit(int fd, const fs::path& tmp, const fs::path& file) {
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    remove_quietly(tmp);
    throw IoError(file, "write", err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    remove_quietly(tmp);
    throw IoError(file, "write", err);
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    remove_quietly(tmp);
    throw IoError(file, "rename a finished temporary onto", err);
  }
  fsync_directory(file);
}

}  // namespace

namespace {
std::string io_message(const fs::path& path, const std::string& action, int err, const std::string& reason) {
  std::string m = "cannot ";
  m += action;
  m += " '";
  m += path.string();
  m += "': ";
  m += err != 0 ? errno_text(err) : reason;
  if (err != 0 && !reason.empty()) {
    m += " (";
    m += reason;
    m += ")";
  }
  m += "; ";
  m += IoError::fix_for(err, path);
  return m;
}
}  // namespace

IoError::IoError(const fs::path& path, const std::string& action, int err, const std::string& reason)
    : std::runtime_error(io_message(path, action, err, reason)), path_(path), errno_(err) {}

std::string IoError::fix_for(int err, const fs::path& path) {
  const std::string dir = parent_or_dot(path).string();
  switch (err) {
    case EFBIG:
      return "the file exceeds the file-size limit (ulimit -f) of this system; raise it, write fewer "
             "fields (output.fields) or choose another --out";
    case ENOSPC:
#ifdef EDQUOT
    case EDQUOT:
#endif
      return "free disk space or choose another --out";
    case EACCES:
    case EPERM:
      return "check the permissions of '" + dir + "' or choose another --out";
    case EROFS:
      return "'" + dir + "' is on a read-only file system; choose another --out";
    case ENOENT:
      return "the directory '" + dir + "' does not exist; create it or choose another --out";
    case ENOTDIR:
      return "a part of '" + dir + "' is a file, not a directory; choose another --out";
    case EISDIR:
      return "a directory has this name; remove it or choose another --out";
    case ENAMETOOLONG:
      return "choose a shorter --out path or scene name";
    case EMFILE:
    case ENFILE:
      return "too many open files; raise the limit (ulimit -n) or close other programs";
    case EIO:
      return "the storage device reported an error; check it or choose another --out";
    default:
      return "check that '" + dir + "' is a writable directory or choose another --out";
  }
}

void write_file_atomic(const fs::path& file, std::string_view content) {
  fs::path tmp;
  const int fd = open_temp(file, tmp);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      ::close(fd);
      remove_quietly(tmp);
      throw IoError(file, "write", err);
    }
    if (n == 0) {  // should not happen for regular files; treat as disk full
      ::close(fd);
      remove_quietly(tmp);
      throw IoError(file, "write", ENOSPC);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  commit(fd, tmp, file);
}

void write_file_atomic_with(const fs::path& file, const std::function<void(const fs::path& tmp)>& writer) {
  fs::path tmp;
  // Reserve the name (so no other writer picks it), then let `writer` replace it.
  const int reserve = open_temp(file, tmp);
  ::close(reserve);
  try {
    writer(tmp);
  } catch (const IoError&) {
    remove_quietly(tmp);
    throw;
  } catch (const std::exception& e) {
    remove_quietly(tmp);
    throw IoError(file, "write", 0, e.what());
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    remove_quietly(tmp);
    throw IoError(file, "write", err, "the writer left no file");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size == 0) {
    ::close(fd);
    remove_quietly(tmp);
    throw IoError(file, "write", 0, "the writer produced an empty file");
  }
  commit(fd, tmp, file);
}

void ensure_directory(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec)) throw IoError(dir, "create directory", ENOTDIR, "it exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir, "create directory", ec.value());
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "create directory", ENOTDIR);
}

}  // namespace mpsfsi
