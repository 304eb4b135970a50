// The mpsfsi command line: run, check, --version, --help.
#pragma once

namespace mpsfsi {

// Parses the arguments, does what they ask and returns the exit code
// (0 ok, 1 output/internal error, 2 bad scene or command line, 3 blow-up).
// Messages go to stderr, results to stdout. Never throws.
int run_cli(int argc, char** argv);

}  // namespace mpsfsi
