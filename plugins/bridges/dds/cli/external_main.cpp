// main() of each DDS client program: the one command its source file registers.
#include "strata/command_line.hpp"

int main(int argc, char** argv) {
  return strata::cli::run_external_command(argc, argv);
}
