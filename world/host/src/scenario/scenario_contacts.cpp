#include "scenario_contacts.hpp"

namespace pb::host {

ContactSettings parseContacts(const pb::config::Value& ct) {
  ContactSettings s;
  if (!ct.defined()) return s;
  ct.allowKeys({"frames", "allowed_ground_links"});
  if (ct["frames"].defined()) s.frames = ct["frames"].names();
  if (ct["allowed_ground_links"].defined()) s.allowed_ground_links = ct["allowed_ground_links"].names();
  return s;
}

}  // namespace pb::host
