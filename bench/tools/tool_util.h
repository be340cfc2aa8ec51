// Small helpers shared by the whole-process baselines in bench/tools (the PNG
// encode floor, the Cairo baseline, the EXR floor): flags, a thread pool over
// an index range, a wall clock and sorted folder listings. Bench-only code.
#pragma once

#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace dogwalk::bench {

// --name value pairs and positional arguments; exits with a usage line on anything else.
class Flags {
 public:
  Flags(int argc, char** argv, const char* usage) : usage_(usage) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.rfind("--", 0) == 0) {
        if (i + 1 >= argc) Fail("missing value for " + a);
        values_[a.substr(2)] = argv[++i];
      } else {
        positional_.push_back(a);
      }
    }
  }
  std::string Get(const std::string& name) const {  // a required flag
    const auto it = values_.find(name);
    if (it == values_.end()) Fail("--" + name + " is required");
    return it->second;
  }
  std::string GetOr(const std::string& name, const std::string& fallback) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  int GetInt(const std::string& name, int fallback) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : std::atoi(it->second.c_str());
  }
  const std::vector<std::string>& positional() const { return positional_; }
  [[noreturn]] void Fail(const std::string& why) const {
    std::fprintf(stderr, "error: %s\nusage: %s\n", why.c_str(), usage_);
    std::exit(2);
  }

 private:
  const char* usage_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

// CPU time of the calling thread, seconds: with other programs on the machine
// it says what the work cost when wall time cannot.
inline double ThreadCpuS() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

inline double NowS() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Calls fn(index, thread_index) for every index in [0, count) on `threads`
// threads, each taking the next index when it is free (like the product's
// parallel_for with grain 1).
inline void ParallelFor(size_t count, int threads,
                        const std::function<void(size_t, int)>& fn) {
  std::atomic<size_t> next{0};
  auto loop = [&](int t) {
    for (size_t i; (i = next.fetch_add(1)) < count;) fn(i, t);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(loop, t);
  loop(0);
  for (std::thread& th : pool) th.join();
}

// ParallelFor over the frames with each thread's CPU time added to
// cpu_s[thread] (sized to `threads`); returns the wall time, seconds. The
// floors time their encoders this one way.
inline double TimedParallelFor(size_t count, int threads, std::vector<double>& cpu_s,
                               const std::function<void(size_t)>& fn) {
  const double start = NowS();
  ParallelFor(count, threads, [&](size_t i, int t) {
    const double c0 = ThreadCpuS();
    fn(i);
    cpu_s[t] += ThreadCpuS() - c0;
  });
  return NowS() - start;
}

// Regular files in `folder` whose names end in `suffix`, sorted by name.
inline std::vector<std::filesystem::path> ListFiles(const std::string& folder,
                                                    const std::string& suffix) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() > suffix.size() && name[0] != '.' &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

inline int DefaultThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

}  // namespace dogwalk::bench
