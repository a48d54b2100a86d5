#include "pushbench/host/text_file.hpp"

#include <fstream>
#include <sstream>

#include "pushbench/host/errors.hpp"

namespace pb::host {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw HostError(path + ": cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace pb::host
