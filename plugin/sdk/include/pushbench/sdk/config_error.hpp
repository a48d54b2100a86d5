// The one exception type of a refused configuration, apart from the reader
// (pushbench/sdk/config.hpp) so that the plugin glue, which needs no yaml-cpp,
// can tell it from any other failure: a create() that throws it (or a type
// derived from it) reports the configuration refused (pb_create_info.config_refused).
#pragma once

#include <stdexcept>

namespace pb::config {

// Every problem found while reading or checking a configuration; what() is one line.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pb::config
