// Telemetry channels of the walking reference: one list of names, one writer
// (docs/locomotion.md, "Telemetry"). A controller registers the names once and
// copies the values every tick; nothing allocates.
#pragma once

#include <cstddef>
#include <pushbench/locomotion/walking_generator.hpp>

namespace pb::locomotion {

// Number of channels and their names, in the order writeWalkingChannels() fills them.
std::size_t walkingChannelCount();
const char* walkingChannelName(std::size_t i);
// Writes walkingChannelCount() values into out.
void writeWalkingChannels(const WalkingReference& r, double* out);

}  // namespace pb::locomotion
