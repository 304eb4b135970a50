#include "app/progress.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mpsfsi {

namespace {

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600) std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else std::snprintf(b, sizeof b, "%02ld:%02ld", t / 60, t % 60);
  return b;
}

}  // namespace

ProgressReporter::ProgressReporter(std::FILE* out, bool terminal, double interval)
    : out_(out), terminal_(terminal), interval_(interval >= 0 ? interval : (terminal ? 0.2 : 5.0)) {}

std::string ProgressReporter::line(const ProgressInfo& p, bool bar) {
  const double frac = p.end > 0 ? std::clamp(p.time / p.end, 0.0, 1.0) : 1.0;
  const double rate = p.wall > 0 ? static_cast<double>(p.step) / p.wall : 0.0;
  const double eta = frac > 0 ? p.wall * (1.0 - frac) / frac : NAN;
  char b[256];
  std::string s;
  if (bar) {
    const int width = 30, full = static_cast<int>(std::floor(frac * width));
    s = "[" + std::string(static_cast<std::size_t>(full), '#') +
        std::string(static_cast<std::size_t>(width - full), '.') + "] ";
  }
  std::snprintf(b, sizeof b, "%5.1f%%  t = %.6g / %.6g s  step %lld  %.1f steps/s  ETA %s",
                100.0 * frac, p.time, p.end, static_cast<long long>(p.step), rate,
                clock_text(eta).c_str());
  return s + b;
}

void ProgressReporter::update(const ProgressInfo& p) {
  const bool last = p.time >= p.end;
  if (p.wall - last_ < interval_ && !last) return;
  last_ = p.wall;
  if (terminal_) {
    std::fprintf(out_, "\r%s\033[K", line(p, true).c_str());
    drawn_ = true;
  } else {
    std::fprintf(out_, "progress: %s\n", line(p, false).c_str());
  }
  std::fflush(out_);
}

void ProgressReporter::done() {
  if (terminal_ && drawn_) std::fputc('\n', out_);
  drawn_ = false;
}

}  // namespace mpsfsi
