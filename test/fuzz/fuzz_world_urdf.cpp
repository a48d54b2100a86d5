// libFuzzer target: the bytes are a URDF file, loaded by the world (pb::world::World:
// reading, validation, and the ODE bodies, joints and geoms built from it).
// The world reads a path, so each input is written to one temporary file first.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pushbench/world/world.hpp"

namespace {

// Made once per process; libFuzzer runs inputs one after another in it.
const std::string& scratchPath() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string templ = std::string(dir && *dir ? dir : "/tmp") + "/pb_fuzz_world_XXXXXX";
    const int fd = ::mkstemp(templ.data());
    if (fd < 0) std::abort();
    ::close(fd);
    return templ;
  }();
  return path;
}

struct RemoveScratch {
  ~RemoveScratch() { std::remove(scratchPath().c_str()); }
} remove_scratch;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = scratchPath();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
  try {
    pb::world::World world(path, pb::world::PhysicsSettings{}, pb::world::HarnessSettings{});
  } catch (const pb::world::WorldError&) {
    // Bad input, reported as the project reports it: not a finding.
  }
  return 0;
}
