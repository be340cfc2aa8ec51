// The bad-input catalogue's cases and runner, shared by bad_input_test.cpp
// and bounds_test.cpp (docs/robustness.md). Header-only: only *_test.cpp
// files are compiled into the test binary.
#pragma once

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_binary.h"

namespace dogwalk::testing {
namespace fs = std::filesystem;

inline std::string DefaultDog() { return ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog"); }
inline std::string LegCycles() { return ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/leg-cycles.txt"); }

// "line:col" of the first `needle` (plus `offset` bytes) in `text`.
inline std::string PositionOf(const std::string& text, const std::string& needle, size_t offset = 0) {
  const size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  const size_t pos = at + offset;
  const size_t line_start = text.rfind('\n', pos == 0 ? 0 : pos - 1);
  const size_t line = std::count(text.begin(), text.begin() + pos, '\n') + 1;
  const size_t col = pos - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  return std::to_string(line) + ":" + std::to_string(col);
}

inline std::string LineOf(const std::string& text, const std::string& needle, size_t offset = 0) {
  const std::string pos = PositionOf(text, needle, offset);
  return pos.substr(0, pos.find(':'));
}

inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

struct BadInput {
  std::string name;
  std::map<std::string, std::string> files;  // written into the test folder first
  // Arguments; "@" at the start of one stands for the test folder. Unless the
  // case sets its own, render gets --output @/out/f.####.png --quiet.
  std::vector<std::string> args;
  int exit_code;
  std::string err;  // "@" stands for the test folder, "%SRC%" for the source tree
  std::vector<std::string> fifos = {};  // named pipes made in the test folder first
};

inline void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

inline const std::string kOk = "duration 1\n0 0\n1 1\n";

inline std::string Expand(std::string s, const std::string& dir) {
  for (auto [from, to] : {std::pair<std::string, std::string>{"%SRC%", DOGWALK_SOURCE_DIR},
                          {"@", dir}}) {
    for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

// Runs a case: writes its files and FIFOs into a fresh folder, runs the
// binary (under `timeout` when `timeout_s` > 0, so a case that would hang
// fails with exit 124 instead), asserts all of stderr, the exit code, an empty
// stdout and that the folder holds exactly what it held before.
inline void ExpectRefused(const BadInput& c, int timeout_s = 0) {
  TempDir dir;
  const std::string d = dir.path().string();
  for (const auto& [name, bytes] : c.files) dir.Write(name, bytes);
  for (const std::string& name : c.fifos) {
    ASSERT_EQ(mkfifo((dir.path() / name).c_str(), 0600), 0) << name;
  }
  const std::vector<std::string> before = Listing(dir.path());
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(Expand(a, d));
  const bool has_output = std::find(args.begin(), args.end(), "--output") != args.end();
  if (args[0] == "render" && !has_output) args.insert(args.end(), {"--output", d + "/out/f.####.png", "--quiet"});
  RunResult r;
  if (timeout_s > 0) {
    args.insert(args.begin(), {"-k", "5", std::to_string(timeout_s), DOGWALK_BINARY});
    r = RunProgram("/usr/bin/timeout", args);
  } else {
    r = RunDogwalk(args);
  }
  EXPECT_NE(r.exit_code, 124) << "timed out after " << timeout_s << " s";
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_EQ(r.err, Expand(c.err, d));
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(Listing(dir.path()), before) << "something was written";
  for (const auto& [name, bytes] : c.files) EXPECT_EQ(ReadAll(dir.path() / name), bytes) << name;
}

}  // namespace dogwalk::testing
