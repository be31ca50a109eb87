// The `diffloc` program: a thin shell over RunCli (bench/cli.h).
#include <iostream>

#include "bench/cli/cli.h"

int main(int argc, char** argv) { return diffloc::RunCli(argc, argv, std::cout, std::cerr); }
