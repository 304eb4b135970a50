// Progress of a run: on a terminal a bar that redraws in place (physical
// time, steps per second, ETA); in a pipe or a file one plain line every few
// seconds, so logs stay readable.
#pragma once

#include <cstdio>

#include "common/driver.hpp"

namespace mpsfsi {

class ProgressReporter {
 public:
  // out: where to write (stderr); terminal: redraw in place; interval: seconds
  // between updates (terminal 0.2 s, pipe 5 s by default).
  ProgressReporter(std::FILE* out, bool terminal, double interval = -1.0);
  void update(const ProgressInfo& p);
  // Ends the bar's line (call once after the run).
  void done();

  // The text of one update (exposed for tests).
  static std::string line(const ProgressInfo& p, bool bar);

 private:
  std::FILE* out_;
  bool terminal_;
  double interval_;
  double last_ = -1e300;
  bool drawn_ = false;
};

}  // namespace mpsfsi
