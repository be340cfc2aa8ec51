#include "dogwalk/dog/dog_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "dogwalk/common/number.h"
#include "dogwalk/common/text_file.h"

namespace dogwalk {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// A whole token as a finite number, in the scripts' number syntax (number.h).
std::optional<double> ToNumber(const std::string& text) { return ParseDecimalNumber(text); }

// A token quoted in a message: shortened, so a file that is no dog definition
// (`dog /etc/passwd`) is never echoed line by line.
std::string Quoted(std::string_view text) { return ShortenedWord(text); }

}  // namespace

DogFile DogFile::Parse(std::string_view text, const std::string& path) {
  DogFile file;
  file.path_ = path;
  DiagnosticList errors;
  std::set<std::string> seen_sections;
  std::set<std::string> seen_keys;  // "section\nkey"
  bool outside_reported = false;
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size() && !errors.full()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    ++line_no;
    pos = eol + 1;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    // Tokenize into words with columns.
    std::vector<DogToken> tokens;
    for (size_t i = 0; i < line.size();) {
      if (IsSpace(line[i])) {
        ++i;
        continue;
      }
      const size_t start = i;
      while (i < line.size() && !IsSpace(line[i])) ++i;
      tokens.push_back({std::string(line.substr(start, i - start)),
                        {path, line_no, static_cast<int>(start) + 1}});
    }
    if (tokens.empty()) continue;
    const DogToken& first = tokens.front();
    if (first.text.front() == '[') {
      // Section header: "[name words]" may span several tokens.
      std::string name;
      for (const DogToken& t : tokens) name += (name.empty() ? "" : " ") + t.text;
      if (name.size() < 3 || name.back() != ']') {
        errors.Add(first.loc,
                   fmt::format("section header must look like '[name]', got '{}'", Quoted(name)));
        continue;
      }
      name = name.substr(1, name.size() - 2);
      if (!seen_sections.insert(name).second) {
        errors.Add(first.loc, fmt::format("section '[{}]' appears twice", Quoted(name)));
        continue;
      }
      file.sections_.push_back({name, first.loc, {}});
      continue;
    }
    if (file.sections_.empty()) {
      // Only the first such line: the others follow from it, and a file that
      // is not a dog definition at all would be echoed line by line.
      if (!outside_reported) {
        errors.Add(first.loc, fmt::format("'{}' is outside any section, expected a '[section]' "
                                          "header first", Quoted(first.text)));
        outside_reported = true;
      }
      continue;
    }
    Section& section = file.sections_.back();
    if (!seen_keys.insert(section.name + "\n" + first.text).second) {
      errors.Add(first.loc,
                 fmt::format("'{}' is set twice in section '[{}]'", Quoted(first.text),
                             Quoted(section.name)));
      continue;
    }
    DogEntry entry{first.text, first.loc, {tokens.begin() + 1, tokens.end()}};
    section.entries.push_back(std::move(entry));
  }
  errors.ThrowIfAny();
  return file;
}

DogFile DogFile::Load(const std::string& path) { return Parse(ReadTextFile(path), path); }

std::string DogFile::Folder() const {
  return std::filesystem::path(path_).parent_path().string();
}

const DogFile::Section* DogFile::FindSection(const std::string& name) const {
  for (const Section& s : sections_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

bool DogFile::HasSection(const std::string& section) const {
  return FindSection(section) != nullptr;
}

const DogEntry* DogFile::Find(const std::string& section, const std::string& key) const {
  const Section* s = FindSection(section);
  if (s == nullptr) return nullptr;
  for (const DogEntry& e : s->entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

std::vector<double> DogFile::Numbers(const std::string& section, const std::string& key,
                                     size_t count, double min, double max,
                                     DiagnosticList& errors) const {
  const DogEntry* e = Find(section, key);
  if (e == nullptr) {
    errors.Add({path_, 0, 0}, fmt::format("section '[{}]' needs '{}'", section, key));
    return std::vector<double>(count, 0.0);
  }
  if (e->values.size() != count) {
    errors.Add(e->loc, fmt::format("'{}' takes {} number(s), got {}", key, count, e->values.size()));
    return std::vector<double>(count, 0.0);
  }
  std::vector<double> out;
  for (const DogToken& t : e->values) {
    const std::optional<double> v = ToNumber(t.text);
    if (!v) {
      errors.Add(t.loc, fmt::format("'{}' must be a number, got '{}'", key, Quoted(t.text)));
      out.push_back(0.0);
    } else if (*v < min || *v > max) {
      errors.Add(t.loc,
                 fmt::format("'{}' must be between {} and {}, got {}", key, min, max, Quoted(t.text)));
      out.push_back(0.0);
    } else {
      out.push_back(*v);
    }
  }
  return out;
}

double DogFile::Number(const std::string& section, const std::string& key, double min, double max,
                       DiagnosticList& errors) const {
  return Numbers(section, key, 1, min, max, errors).front();
}

double DogFile::NumberOr(const std::string& section, const std::string& key, double fallback,
                         double min, double max, DiagnosticList& errors) const {
  if (Find(section, key) == nullptr) return fallback;
  return Number(section, key, min, max, errors);
}

std::string DogFile::Word(const std::string& section, const std::string& key,
                          DiagnosticList& errors) const {
  const DogEntry* e = Find(section, key);
  if (e == nullptr) {
    errors.Add({path_, 0, 0}, fmt::format("section '[{}]' needs '{}'", section, key));
    return {};
  }
  if (e->values.size() != 1) {
    errors.Add(e->loc, fmt::format("'{}' takes one word, got {}", key, e->values.size()));
    return {};
  }
  return e->values.front().text;
}

std::vector<std::string> DogFile::SectionsWithPrefix(const std::string& prefix) const {
  std::vector<std::string> names;
  for (const Section& s : sections_) {
    if (s.name.compare(0, prefix.size(), prefix) == 0) names.push_back(s.name);
  }
  return names;
}

const std::vector<DogEntry>& DogFile::Entries(const std::string& section) const {
  static const std::vector<DogEntry> kNone;
  const Section* s = FindSection(section);
  return s == nullptr ? kNone : s->entries;
}

FileLoc DogFile::SectionLoc(const std::string& section) const {
  const Section* s = FindSection(section);
  return s == nullptr ? FileLoc{path_, 0, 0} : s->loc;
}

}  // namespace dogwalk
