#include "app/cli.hpp"

int main(int argc, char** argv) { return mpsfsi::run_cli(argc, argv); }
