#include "pushbench/host/record/run_log.hpp"

#include <algorithm>
#include <string>

namespace pb::host {

bool isTimingChannel(const std::string& n) {
  auto ends = [&n](const char* suffix) {
    const std::size_t k = std::char_traits<char>::length(suffix);
    return n.size() >= k && n.compare(n.size() - k, k, suffix) == 0;
  };
  return ends("_us") || ends(".us");
}

std::string channelNameProblem(const std::string& name) {
  if (name.empty()) return "a channel name may not be empty";
  for (const char ch : name) {
    if (ch == ',' || ch == '"') return "a channel name may not contain '" + std::string(1, ch) + "'";
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return "a channel name may not contain a control character";
  }
  return "";
}

void RunLog::group(std::string name, std::string description) {
  if (writer_) throw HostError("run log: internal error: group " + name + " declared after open()");
  groups_.push_back({std::move(name), std::move(description), {}, {}, {}});
}

void RunLog::add(std::string name, const double* source, const char* unit) {
  if (writer_) throw HostError("run log: internal error: channel " + name + " declared after open()");
  if (groups_.empty()) throw HostError("run log: internal error: channel " + name + " outside a group");
  if (const std::string p = channelNameProblem(name); !p.empty())
    throw HostError("log channel '" + name + "': " + p);
  LogGroup& g = groups_.back();
  g.channels.push_back(std::move(name));
  g.units.emplace_back(unit);
  g.sources.push_back(source);
  sources_.push_back(source);
}

void RunLog::addXyz(const std::string& prefix, const double* source, const char* unit) {
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) add(prefix + "." + axes[i], source + i, unit);
}

void RunLog::addWxyz(const std::string& prefix, const double* source) {
  const char* axes[] = {"w", "x", "y", "z"};
  for (int i = 0; i < 4; ++i) add(prefix + "." + axes[i], source + i, "");
}

void RunLog::keepGroups(const std::vector<std::string>& names) {
  if (names.empty()) return;
  std::vector<LogGroup> kept;
  sources_.clear();
  for (auto& g : groups_) {
    if (std::find(names.begin(), names.end(), g.name) == names.end()) continue;
    sources_.insert(sources_.end(), g.sources.begin(), g.sources.end());
    kept.push_back(std::move(g));
  }
  groups_ = std::move(kept);
}

void RunLog::open(std::unique_ptr<LogWriter> writer) {
  row_.assign(sources_.size(), 0.0);
  writer_ = std::move(writer);
}

void RunLog::writeRow() {
  if (!writer_) return;
  for (std::size_t i = 0; i < sources_.size(); ++i) row_[i] = *sources_[i];
  writer_->writeRow(row_.data());
}

void RunLog::close() {
  if (!writer_) return;
  std::unique_ptr<LogWriter> w = std::move(writer_);
  w->close();
}

std::vector<std::string> RunLog::columns() const {
  std::vector<std::string> out;
  for (const auto& g : groups_) out.insert(out.end(), g.channels.begin(), g.channels.end());
  return out;
}

}  // namespace pb::host
