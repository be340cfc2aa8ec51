#include "dogwalk/dog/raw_dog.h"

namespace dogwalk {

const DogSourceMap::Key* DogSourceMap::Find(const std::string& section,
                                            const std::string& key) const {
  const auto it = keys.find({section, key});
  return it == keys.end() ? nullptr : &it->second;
}

FileLoc DogSourceMap::SectionLoc(const std::string& section) const {
  const auto it = sections.find(section);
  return it == sections.end() ? FileLoc{path, 0, 0} : it->second;
}

FileLoc DogSourceMap::KeyLoc(const std::string& section, const std::string& key) const {
  const Key* k = Find(section, key);
  return k != nullptr ? k->loc : SectionLoc(section);
}

}  // namespace dogwalk
