// Plugin loading and the ABI checks (docs/abi.md "What the host checks").
#include "pushbench/host/run/plugin.hpp"

#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#ifndef PUSHBENCH_PLUGIN_DIR
#define PUSHBENCH_PLUGIN_DIR ""
#endif
#ifndef PUSHBENCH_INSTALL_PLUGIN_DIR
#define PUSHBENCH_INSTALL_PLUGIN_DIR "lib/pushbench/plugins"
#endif

namespace fs = std::filesystem;

namespace pb::host {

namespace {

// dlerror() text is often "FILE: cannot open shared object file: ..."; strip
// a leading copy of the path so the message names the file once.
std::string dlReason(const std::string& path) {
  const char* e = dlerror();
  std::string s = e ? e : "unknown dlopen error";
  if (s.rfind(path + ": ", 0) == 0) s = s.substr(path.size() + 2);
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

bool isNonEmpty(const char* s) { return s != nullptr && s[0] != '\0'; }

// Bytes of pattern on either side of a buffer the plugin writes: a write just
// before or after it changes the pattern instead of the host's memory.
constexpr std::size_t kGuardBytes = 64;
constexpr unsigned char kGuardByte = 0xA5;

// `T` between two guard areas, checked after each call that writes it.
template <class T>
struct Guarded {
  unsigned char before[kGuardBytes];
  T value;
  unsigned char after[kGuardBytes];
  Guarded() : value() {
    std::memset(before, kGuardByte, kGuardBytes);
    std::memset(after, kGuardByte, kGuardBytes);
  }
  bool intact() const {
    for (std::size_t i = 0; i < kGuardBytes; ++i)
      if (before[i] != kGuardByte || after[i] != kGuardByte) return false;
    return true;
  }
};

constexpr uint32_t kErrorCapacity = 512;
struct ErrorText {
  char text[kErrorCapacity];
};

}  // namespace

std::shared_ptr<Plugin> Plugin::load(const std::string& path) {
  std::shared_ptr<Plugin> p(new Plugin());
  p->path_ = path;
  if (!fs::exists(path)) throw PluginError(path + ": no such file");
  dlerror();
  // RTLD_LOCAL: the plugin's symbols never resolve another plugin's references.
  p->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!p->handle_) throw PluginError(path + ": cannot load: " + dlReason(path));
  dlerror();
  void* sym = dlsym(p->handle_, PB_ENTRY_SYMBOL);
  if (!sym) throw PluginError(path + ": not a pushbench controller: no symbol '" PB_ENTRY_SYMBOL "'");
  pb_entry_fn entry;
  static_assert(sizeof(entry) == sizeof(sym), "function and object pointers differ in size");
  std::memcpy(&entry, &sym, sizeof(entry));  // POSIX: dlsym results convert to function pointers
  const pb_controller_api* api = entry();
  if (!api) throw PluginError(path + ": " PB_ENTRY_SYMBOL "() returned NULL");
  // struct_size first: it is the one field every version shares, and it tells
  // how much of the table may be read at all.
  constexpr std::size_t kVersionEnd = offsetof(pb_controller_api, abi_minor) + sizeof(uint32_t);
  if (api->struct_size < kVersionEnd)
    throw PluginError(path + ": table size " + std::to_string(api->struct_size) + " < " +
                      std::to_string(kMinor0TableSize));
  if (!pb_abi_compatible(api->abi_major, api->abi_minor))
    throw PluginError(path + ": ABI major " + std::to_string(api->abi_major) + ", host speaks " +
                      std::to_string(PB_ABI_MAJOR));
  if (api->struct_size < kMinor0TableSize)
    throw PluginError(path + ": table size " + std::to_string(api->struct_size) + " < " +
                      std::to_string(kMinor0TableSize));
  const struct {
    const char* name;
    bool ok;
  } fns[] = {{"create", api->create != nullptr},       {"reset", api->reset != nullptr},
             {"step", api->step != nullptr},           {"destroy", api->destroy != nullptr},
             {"last_error", api->last_error != nullptr}, {"telemetry", api->telemetry != nullptr}};
  for (const auto& f : fns)
    if (!f.ok) throw PluginError(path + ": function '" + f.name + "' is NULL");
  if (!isNonEmpty(api->name)) throw PluginError(path + ": empty controller name");
  p->api_ = api;
  return p;
}

Plugin::~Plugin() {
  if (handle_) dlclose(handle_);
}

std::string Plugin::name() const { return api_->name; }
std::string Plugin::version() const { return api_->version ? api_->version : ""; }
std::string Plugin::description() const { return api_->description ? api_->description : ""; }

std::vector<std::string> pluginSearchPath() {
  std::vector<std::string> dirs;
  if (std::strlen(PUSHBENCH_PLUGIN_DIR) > 0) dirs.push_back(PUSHBENCH_PLUGIN_DIR);
  // An installed pushbench finds its plugins relative to its own binary: <prefix>/bin/pushbench.
  char exe[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0) {
    exe[n] = '\0';
    fs::path installed = fs::path(exe).parent_path().parent_path() / PUSHBENCH_INSTALL_PLUGIN_DIR;
    std::error_code ec;
    if (fs::is_directory(installed, ec) && installed.string() != PUSHBENCH_PLUGIN_DIR)
      dirs.push_back(installed.string());
  }
  if (const char* env = std::getenv("PUSHBENCH_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) dirs.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  return dirs;
}

std::string resolveController(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 3 && name_or_path.compare(name_or_path.size() - 3, 3, ".so") == 0);
  if (is_path) {
    std::error_code ec;
    fs::path abs = fs::absolute(name_or_path, ec);
    return ec ? name_or_path : abs.lexically_normal().string();
  }
  if (name_or_path.empty()) throw PluginError("--controller: empty controller name");
  std::string searched;
  for (const auto& dir : pluginSearchPath()) {
    fs::path candidate = fs::path(dir) / (name_or_path + ".so");
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    searched += (searched.empty() ? "" : ":") + dir;
  }
  throw PluginError(name_or_path + ": no controller of that name (searched " +
                    (searched.empty() ? std::string("nothing: no plugin folder") : searched) +
                    "; set PUSHBENCH_PLUGIN_PATH or give a path)");
}

Controller::Controller(std::shared_ptr<Plugin> plugin, const pb_create_info& info) : plugin_(std::move(plugin)) {
  Guarded<ErrorText> error;
  std::memset(error.value.text, 0, kErrorCapacity);
  handle_ = plugin_->api().create(&info, error.value.text, kErrorCapacity);
  if (!error.intact()) {
    if (handle_) plugin_->api().destroy(handle_);
    throw PluginError(plugin_->path() + ": create wrote outside its error buffer (" + std::to_string(kErrorCapacity) +
                      " bytes, error_capacity)");
  }
  error.value.text[kErrorCapacity - 1] = '\0';
  if (!handle_) {
    std::string msg = error.value.text[0] ? error.value.text : "no reason given";
    for (char& c : msg)
      if (c == '\n') c = ' ';
    throw PluginError(plugin_->path() + ": create failed: " + msg);
  }
  // The names are copied and checked before destroy() can free them.
  const std::string problem = readTelemetryNames();
  if (!problem.empty()) {
    plugin_->api().destroy(handle_);
    throw PluginError(plugin_->path() + ": telemetry(): " + problem);
  }
}

std::string Controller::readTelemetryNames() {
  Guarded<pb_telemetry> t;
  t.value.struct_size = sizeof(pb_telemetry);
  if (plugin_->api().telemetry(handle_, &t.value) != PB_OK) return "failed";
  if (!t.intact()) return "wrote outside its pb_telemetry";
  if (t.value.count > 0 && t.value.names == nullptr)
    return std::to_string(t.value.count) + " channels but names is NULL";
  if (t.value.count > kMaxTelemetryChannels)
    return std::to_string(t.value.count) + " channels, beyond the limit of " + std::to_string(kMaxTelemetryChannels);
  for (uint32_t i = 0; i < t.value.count; ++i) {
    if (t.value.names[i] == nullptr) return "channel " + std::to_string(i) + " has no name";
    telemetry_names_.emplace_back(t.value.names[i]);
  }
  for (std::size_t i = 0; i < telemetry_names_.size(); ++i) {
    const std::string& name = telemetry_names_[i];
    if (name.empty()) return "channel " + std::to_string(i) + " has no name";
    for (char ch : name)
      if (ch == ',' || ch == '"' || static_cast<unsigned char>(ch) < 0x20)
        return "channel '" + name + "' holds a comma, a quote or a control character (it names a log.csv column)";
  }
  std::vector<std::string> sorted = telemetry_names_;
  std::sort(sorted.begin(), sorted.end());
  if (auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
    return "channel '" + *twice + "' is named twice (each name is one log column)";
  return "";
}

Controller::~Controller() { plugin_->api().destroy(handle_); }

std::string Controller::lastError() const {
  const char* e = plugin_->api().last_error(handle_);
  std::string s = isNonEmpty(e) ? e : "no reason given";
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

const double* Controller::telemetryValues() const {
  Guarded<pb_telemetry> t;
  t.value.struct_size = sizeof(pb_telemetry);
  if (plugin_->api().telemetry(handle_, &t.value) != PB_OK || !t.intact() || t.value.count != telemetry_names_.size())
    return nullptr;
  return t.value.values;
}

}  // namespace pb::host
