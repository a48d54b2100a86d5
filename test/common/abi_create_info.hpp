// Builds the pb_robot_description + pb_create_info a test or benchmark hands to a
// plugin's create(), owning every string the ABI structs point into. Header-only
// (benchmarks include it too). Not copyable or movable: the structs point into it.
#pragma once

#include <pushbench/controller_abi.h>

#include <string>
#include <vector>

namespace pbtest {

class AbiCreateInfo {
 public:
  AbiCreateInfo(std::string urdf_text, std::string urdf_path, std::vector<std::string> joint_names,
                std::vector<std::string> contact_frames, std::string config_text, std::string config_path,
                double control_period = 1e-3)
      : urdf_text_(std::move(urdf_text)),
        urdf_path_(std::move(urdf_path)),
        joints_(std::move(joint_names)),
        contacts_(std::move(contact_frames)),
        config_text_(std::move(config_text)),
        config_path_(std::move(config_path)) {
    for (const auto& n : joints_) joint_ptrs_.push_back(n.c_str());
    for (const auto& n : contacts_) contact_ptrs_.push_back(n.c_str());
    robot_.struct_size = sizeof robot_;
    robot_.urdf_text = urdf_text_.c_str();
    robot_.urdf_length = urdf_text_.size();
    robot_.urdf_path = urdf_path_.c_str();
    robot_.num_joints = static_cast<uint32_t>(joint_ptrs_.size());
    robot_.joint_names = joint_ptrs_.data();
    robot_.num_contacts = static_cast<uint32_t>(contact_ptrs_.size());
    robot_.contact_frames = contact_ptrs_.data();
    robot_.gravity[2] = -9.81;
    info_.struct_size = sizeof info_;
    info_.robot = &robot_;
    info_.control_period = control_period;
    info_.config_text = config_text_.c_str();
    info_.config_length = config_text_.size();
    info_.config_path = config_path_.c_str();
    info_.host_abi_major = PB_ABI_MAJOR;
    info_.host_abi_minor = PB_ABI_MINOR;
  }
  AbiCreateInfo(const AbiCreateInfo&) = delete;
  AbiCreateInfo& operator=(const AbiCreateInfo&) = delete;

  const pb_create_info* get() const { return &info_; }
  const pb_robot_description& robot() const { return robot_; }

 private:
  std::string urdf_text_, urdf_path_;
  std::vector<std::string> joints_, contacts_;
  std::string config_text_, config_path_;
  std::vector<const char*> joint_ptrs_, contact_ptrs_;
  pb_robot_description robot_{};
  pb_create_info info_{};
};

}  // namespace pbtest
