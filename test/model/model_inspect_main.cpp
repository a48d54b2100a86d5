// Stand-alone driver for runModelInspect, so the ctest test does not depend on
// the full `pushbench` executable.
#include "model_inspect.hpp"

int main(int argc, char** argv) {
  // argv[0] plays the role of "inspect".
  return pb::cli::runModelInspect(argc, argv);
}
