// Helpers of the end-to-end tests of the mpsfsi binary (tests/app): run it in
// sh and capture what it prints, quote paths for sh, read a file's bytes.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifndef MPSFSI_BINARY
#error "the mpsfsi binary is needed for these tests"
#endif

namespace mpsfsi::test {

struct RunResult {
  int rc = -1;          // exit code; -1 if the command did not exit normally
  std::string output;   // stdout and stderr
};

// s quoted for sh: 'a b' -> "'a b'", with embedded quotes escaped.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `prefix mpsfsi args` in sh (prefix: shell commands or variable
// assignments, e.g. "ulimit -f 64;"); OMP_WAIT_POLICY=passive keeps idle
// OpenMP threads from spinning on the 2 shared cores.
inline RunResult run_binary(const std::string& args, const std::string& prefix = "") {
  const std::string cmd = prefix + " OMP_WAIT_POLICY=passive " + quote(MPSFSI_BINARY) + " " + args + " 2>&1";
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The whole file, byte for byte ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace mpsfsi::test
