#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

int Skeleton::Find(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace dogwalk
