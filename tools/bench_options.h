#pragma once
// The command line both benchmark programs share, and their median.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace swarmsim::bench {

struct Options {
  std::string scenario = SWARMSIM_SOURCE_DIR "/scenarios/interference/narrow_nest.yaml";
  int runs = 5;
  bool quick = false;  // fewer steps or frames: a smoke test of the benchmark
};

// Exits with status 2 and the usage on anything else.
inline Options parseOptions(int argc, char** argv, const char* program) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      o.runs = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--quick")) {
      o.quick = true;
    } else if (!std::strcmp(argv[i], "--scenario") && i + 1 < argc) {
      o.scenario = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: %s [--runs N] [--quick] [--scenario FILE]\n"
                   "  --runs N         repetitions; the median is reported (default 5)\n"
                   "  --quick          a smoke test of the benchmark: far less work\n"
                   "  --scenario FILE  instead of E1 narrow_nest (needs its `robots` parameter)\n",
                   program);
      std::exit(2);
    }
  }
  return o;
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace swarmsim::bench
