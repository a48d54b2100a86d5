#include "pushbench/host/util/text_file.hpp"

#include <pushbench/sdk/config.hpp>

#include "pushbench/host/util/errors.hpp"

namespace pb::host {

std::string readTextFile(const std::string& path) {
  try {
    return pb::config::readFile(path);
  } catch (const pb::config::ConfigError& e) {
    throw HostError(e.what());
  }
}

}  // namespace pb::host
