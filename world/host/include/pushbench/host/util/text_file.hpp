// Whole-file reads for the host's readers of run folders and viewer assets.
#pragma once

#include <string>

namespace pb::host {

// The file's bytes, bounded as pb::config::readFile. Throws HostError "PATH: cannot read the file: PROBLEM".
std::string readTextFile(const std::string& path);

}  // namespace pb::host
