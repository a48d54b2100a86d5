// libFuzzer target: the bytes are a scenario file's text, read and validated by
// pb::host::parseScenario (what loadScenario runs after reading the file).
// Relative paths resolve against the shipped scenarios/ folder, so that inputs
// mutated from the seed corpus still reach the robot and controller sections.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)pb::host::parseScenario(text, "fuzz.yaml", PUSHBENCH_FUZZ_SCENARIO_DIR);
  } catch (const pb::host::ScenarioError&) {
    // Bad input, reported as the project reports it: not a finding.
  }
  return 0;
}
