#include "pushbench/host/run/termination.hpp"

#include <algorithm>

#include "pushbench/host/util/format.hpp"

namespace pb::host {

std::string bodyOf(const Scenario& sc, const pb::world::World& world, const std::string& link, const std::string& place) {
  for (const auto& b : world.bodies()) {
    if (b.link == link) return b.link;
    if (std::find(b.merged.begin(), b.merged.end(), link) != b.merged.end()) return b.link;
  }
  throw ScenarioError(sc.file + ": " + place + ": no link '" + link + "' with a body in " + sc.robot);
}

FallDetector::FallDetector(const Scenario& sc, const pb::world::World& world, const std::vector<std::string>& contact_bodies)
    : settings_(sc.termination) {
  for (const auto& b : world.bodies()) body_names_.push_back(b.link);
  allowed_.assign(body_names_.size(), 0);
  auto allow = [&](const std::string& body) { allowed_[static_cast<std::size_t>(world.bodyOfLink(world.linkId(body)))] = 1; };
  for (const auto& b : contact_bodies) allow(b);
  for (std::size_t i = 0; i < sc.allowed_ground_links.size(); ++i)
    allow(bodyOf(sc, world, sc.allowed_ground_links[i], "contacts.allowed_ground_links." + std::to_string(i)));
  for (std::size_t i = 0; i < settings_.must_stay_in_contact.size(); ++i) {
    const auto& cr = settings_.must_stay_in_contact[i];
    Rule rule{{}, cr.from, cr.to};
    for (std::size_t j = 0; j < cr.links.size(); ++j) {
      const std::string place = "termination.must_stay_in_contact." + std::to_string(i) + ".links." + std::to_string(j);
      const std::string body = bodyOf(sc, world, cr.links[j], place);
      auto it = std::find(rule_bodies_.begin(), rule_bodies_.end(), body);
      if (it == rule_bodies_.end()) {
        it = rule_bodies_.insert(rule_bodies_.end(), body);
        rule_links_.push_back(world.linkId(body));
      }
      rule.bodies.push_back(static_cast<std::size_t>(it - rule_bodies_.begin()));
    }
    rules_.push_back(rule);
  }
}

std::string FallDetector::checkHeight(const pb::world::RobotState& s) const {
  if (!(s.base_position.z() < settings_.min_base_height)) return "";
  const auto [z, lim] = formatDistinct(s.base_position.z(), settings_.min_base_height);
  return "base height " + z + " m < " + lim + " m at t=" + formatNumber(s.time, "%.3f");
}

std::string FallDetector::checkGroundContact(const pb::world::World& world, double t) const {
  if (!settings_.non_foot_contact) return "";
  const std::vector<char>& touched = world.bodiesTouchingGround();
  for (std::size_t b = 0; b < touched.size(); ++b)
    if (touched[b] && !allowed_[b]) return "link " + body_names_[b] + " touched the ground at t=" + formatNumber(t, "%.3f");
  return "";
}

std::string FallDetector::checkRules(const pb::world::World& world, double t) const {
  pb::world::ContactReading reading;  // its link name stays empty: no allocation
  for (const auto& rule : rules_) {
    if (t < rule.from - 1e-9 || t > rule.to + 1e-9) continue;
    for (std::size_t b : rule.bodies) {
      world.readContact(rule_links_[b], reading);
      if (!reading.in_contact)
        return "link " + rule_bodies_[b] + " left contact at t=" + formatNumber(t, "%.3f") + " (must stay in contact from " +
               formatNumber(rule.from, "%.3f") + " s)";
    }
  }
  return "";
}

std::string FallDetector::check(const pb::world::World& world, const pb::world::RobotState& s) const {
  std::string reason = checkHeight(s);
  if (reason.empty()) reason = checkGroundContact(world, s.time);
  if (reason.empty()) reason = checkRules(world, s.time);
  return reason;
}

}  // namespace pb::host
