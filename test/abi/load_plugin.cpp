// pb_load_plugin FILE: load FILE with the host's loader (all ABI checks) and
// print "NAME VERSION"; on failure print the loader's message, exit 2.
#include <cstdio>
#include <exception>

#include "pushbench/host/run/plugin.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: pb_load_plugin FILE\n");
    return 2;
  }
  try {
    auto p = pb::host::Plugin::load(argv[1]);
    std::printf("%s %s\n", p->name().c_str(), p->version().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
