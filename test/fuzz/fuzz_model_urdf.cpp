// libFuzzer target: the bytes are a URDF document, parsed into the controller's
// rigid-body model (pb::model::buildModelFromUrdfString, plugin/model parse_urdf).
#include <cstddef>
#include <cstdint>
#include <string>

#include "pushbench/model/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    (void)pb::model::buildModelFromUrdfString(xml, "fuzz.urdf");
  } catch (const pb::model::ModelError&) {
    // Bad input, reported as the project reports it: not a finding.
  }
  return 0;
}
