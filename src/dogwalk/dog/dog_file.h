// The dog definition file (scenes/dogs/*.dog, documented in docs/dog-format.md):
// `[section]` headers and `key value value ...` lines, '#' comments.
// This module only tokenizes and gives typed, position-aware access; the one
// loader (dog/dog_loader.h) reads every section into a plain RawDog, and no
// later stage sees this file's tokens.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

struct DogToken {
  std::string text;
  FileLoc loc;
};

struct DogEntry {
  std::string key;
  FileLoc loc;                  // of the key
  std::vector<DogToken> values;
};

class DogFile {
 public:
  // Tokenizes; throws InputError on malformed lines, duplicate sections or keys.
  static DogFile Parse(std::string_view text, const std::string& path);
  // Reads and parses `path` (ReadTextFile's checks apply).
  static DogFile Load(const std::string& path);

  const std::string& path() const { return path_; }
  // The folder holding the file, for resolving relative paths inside it.
  std::string Folder() const;

  bool HasSection(const std::string& section) const;
  // nullptr when absent.
  const DogEntry* Find(const std::string& section, const std::string& key) const;

  // Typed getters: on a problem they add a diagnostic to `errors` and return
  // a harmless value (0 / empty), so one load reports every problem at once.
  // A missing key is an error naming the section and key.
  double Number(const std::string& section, const std::string& key, double min, double max,
                DiagnosticList& errors) const;
  std::vector<double> Numbers(const std::string& section, const std::string& key, size_t count,
                              double min, double max, DiagnosticList& errors) const;
  std::string Word(const std::string& section, const std::string& key,
                   DiagnosticList& errors) const;
  // Like Number but returns `fallback` when the key is absent.
  double NumberOr(const std::string& section, const std::string& key, double fallback,
                  double min, double max, DiagnosticList& errors) const;

  // Sections whose name starts with `prefix` (e.g. "curve "; "" for all), in file order.
  std::vector<std::string> SectionsWithPrefix(const std::string& prefix) const;
  // Entries of a section in file order.
  const std::vector<DogEntry>& Entries(const std::string& section) const;
  FileLoc SectionLoc(const std::string& section) const;

 private:
  struct Section {
    std::string name;
    FileLoc loc;
    std::vector<DogEntry> entries;
  };
  const Section* FindSection(const std::string& name) const;

  std::string path_;
  std::vector<Section> sections_;
};

}  // namespace dogwalk
