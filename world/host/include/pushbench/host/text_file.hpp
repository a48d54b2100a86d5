// Whole-file reads for the host's readers of run folders and viewer assets.
#pragma once

#include <string>

namespace pb::host {

// The file's bytes. Throws HostError "PATH: cannot read the file".
std::string readTextFile(const std::string& path);

}  // namespace pb::host
