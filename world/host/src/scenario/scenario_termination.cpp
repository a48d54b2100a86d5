#include "scenario_termination.hpp"

namespace pb::host {

namespace {

ContactRule parseContactRule(const pb::config::Value& r) {
  using namespace pb::config;
  r.allowKeys({"links", "from", "to"});
  ContactRule rule;
  if (r["links"].defined()) rule.links = r["links"].names();
  if (rule.links.empty()) r.source().fail(r.node(), r["links"].path(), "must name at least one link");
  rule.from = r.number("from", 0.0, atLeast(0.0));
  rule.to = r.number("to", rule.to, atLeast(0.0).orInfinite());
  if (!(rule.to > rule.from)) r.fail("must have to > from");
  return rule;
}

}  // namespace

Termination parseTermination(const pb::config::Value& t) {
  using namespace pb::config;
  Termination T;
  if (!t.defined()) return T;
  t.allowKeys({"min_base_height", "non_foot_contact", "must_stay_in_contact", "end_on_fall"});
  T.min_base_height = t.number("min_base_height", T.min_base_height, any().orInfinite());
  T.non_foot_contact = t.boolean("non_foot_contact", T.non_foot_contact);
  T.end_on_fall = t.boolean("end_on_fall", T.end_on_fall);
  if (const Value m = t["must_stay_in_contact"]; m.defined()) {
    if (!m.isList()) m.fail("must be a list of {links, from, to}, got " + describe(m.node()));
    for (std::size_t i = 0; i < m.size(); ++i) T.must_stay_in_contact.push_back(parseContactRule(m[i]));
  }
  return T;
}

}  // namespace pb::host
