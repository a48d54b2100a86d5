// Loading controller plugins: dlopen + the ABI checks of docs/abi.md, and a
// RAII wrapper around one controller instance.
#pragma once

#include <pushbench/controller_abi.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "pushbench/host/util/errors.hpp"

namespace pb::host {

// Size of the minor-0 table: every field up to and including `telemetry`.
// Frozen forever: later minors append fields, so a larger table is fine.
constexpr std::size_t kMinor0TableSize = offsetof(pb_controller_api, telemetry) + sizeof(void*);

// Telemetry channels a controller may declare (each is a log column). The HDF5
// log keeps a group's channel names and units in attributes of its dataset's
// object header, 64 KiB at most, 16 bytes a name: past about 4000 channels the
// log cannot be written. 2000 is 8 times the most a shipped controller has
// (250: the adaptive WBLC on Valkyrie walking).
constexpr uint32_t kMaxTelemetryChannels = 2000;

// A loaded, checked plugin file. The library stays loaded while the object lives.
class Plugin {
 public:
  // dlopen(path, RTLD_NOW | RTLD_LOCAL) and check the table. Throws PluginError
  // "FILE: PROBLEM" (one line) on any failure.
  static std::shared_ptr<Plugin> load(const std::string& path);
  ~Plugin();
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  const pb_controller_api& api() const { return *api_; }
  const std::string& path() const { return path_; }
  std::string name() const;
  std::string version() const;
  std::string description() const;

 private:
  Plugin() = default;
  void* handle_ = nullptr;
  const pb_controller_api* api_ = nullptr;
  std::string path_;
};

// Where controller names are looked up, in order: the build's plugin folder
// (compiled in), the install's plugin folder next to the executable, then each
// entry of $PUSHBENCH_PLUGIN_PATH (colon-separated).
std::vector<std::string> pluginSearchPath();

// NAME (no '/', no ".so") → first "<dir>/NAME.so" on the search path; anything
// else is a path, made absolute. Throws PluginError if nothing is found.
std::string resolveController(const std::string& name_or_path);

// One controller instance: create() in the constructor, destroy() in the destructor.
class Controller {
 public:
  // Throws PluginError "FILE: create failed: <plugin message>" if create returns NULL,
  // "FILE: create wrote outside its error buffer" or "FILE: telemetry(): PROBLEM"
  // (a name that is missing, repeated, or cannot be a log column; too many channels).
  Controller(std::shared_ptr<Plugin> plugin, const pb_create_info& info);
  ~Controller();
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  const Plugin& plugin() const { return *plugin_; }
  // These return the plugin's status code; lastError() gives the reason of a PB_ERROR.
  int32_t reset(const pb_state& s) { return plugin_->api().reset(handle_, &s); }
  int32_t step(const pb_state& s, pb_command& c) { return plugin_->api().step(handle_, &s, &c); }
  std::string lastError() const;
  // Telemetry names (fixed after create) and a pointer to the current values.
  const std::vector<std::string>& telemetryNames() const { return telemetry_names_; }
  // NULL if telemetry() fails, changes its channel count or writes outside its pb_telemetry.
  const double* telemetryValues() const;

 private:
  std::string readTelemetryNames();  // "" or the problem
  std::shared_ptr<Plugin> plugin_;
  pb_controller* handle_ = nullptr;
  std::vector<std::string> telemetry_names_;
};

}  // namespace pb::host
