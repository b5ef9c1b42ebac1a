// c3d_oracle [--ours-only] FILE...: each file read by OrthoGait's reader and by ezc3d, one JSON
// line per file ({"file": ..., and C3dComparison's fields}); tools/c3d_files_table.py makes
// docs/c3d_files.md from it.
// c3d_oracle --bench RUNS FILE: the time each reader takes on FILE, from its bytes on disk to its
// frames in memory, as JSON medians over RUNS runs (bench/c3d_read.json).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>

#include "bench/timing.hpp"
#include "c3d_oracle.hpp"
#include "ezc3d/ezc3d_all.h"
#include "formats/c3d_file.hpp"

namespace {

// Median ms of one read over `runs` runs (bench/timing.hpp's batches of one call).
double median_ms(int runs, const std::function<void()>& read) {
  return og::bench::ns_per_call(runs, 1, read) / 1e6;
}

int bench(int runs, const std::string& path) {
  std::size_t frames = 0, bytes = 0;
  const double ours = median_ms(runs, [&] {
    // One read of the whole file (as the service has the bytes), not a character at a time.
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    std::string b(static_cast<std::size_t>(in.tellg()), '\0');
    in.seekg(0);
    in.read(b.data(), static_cast<std::streamsize>(b.size()));
    bytes = b.size();
    frames = og::api::read_c3d(b, "file").frames;
  });
  const double theirs = median_ms(runs, [&] { ezc3d::c3d e(path); });
  std::printf(
      "{\"file\":\"%s\",\"bytes\":%zu,\"frames\":%zu,\"runs\":%d,\"orthogait_median_ms\":%.2f,"
      "\"ezc3d_median_ms\":%.2f,\"ratio\":%.1f}\n",
      path.c_str(), bytes, frames, runs, ours, theirs, theirs / ours);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--bench") return bench(std::atoi(argv[2]), argv[3]);
  const bool ours_only = argc > 1 && std::string(argv[1]) == "--ours-only";
  for (int i = ours_only ? 2 : 1; i < argc; ++i) {
    const std::string line = og::oracle::compare_with_ezc3d(argv[i], !ours_only).json();
    std::string name;
    for (const char* p = argv[i]; *p; ++p) name += (*p == '"' || *p == '\\') ? '_' : *p;
    std::printf("{\"file\":\"%s\",%s\n", name.c_str(), line.c_str() + 1);
    std::fflush(stdout);
  }
  return 0;
}
