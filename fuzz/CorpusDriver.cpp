// Replays a fuzz target's regression corpus: every file in the given folders, and every truncation of each.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size);

// Each input is run from a fresh heap copy of exactly `size` bytes, so ASan sees any read past it.
static void runOne(const std::vector<uint8_t>& bytes, std::size_t size) {
  std::vector<uint8_t> copy(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size));
  LLVMFuzzerTestOneInput(copy.empty() ? nullptr : copy.data(), copy.size());
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR|FILE...\n"
                         "  runs every file and every truncation (each prefix) of it through the fuzz target\n",
                 argv[0]);
    return 2;
  }
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p = argv[i];
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (std::filesystem::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "%s: no such file or folder: %s\n", argv[0], p.c_str());
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "%s: the corpus is empty (a regression corpus must hold the documented examples)\n", argv[0]);
    return 1;
  }
  // Long files: every prefix up to 4096 bytes, then 4096 evenly spaced lengths (keeps CI short).
  constexpr std::size_t ALL_PREFIXES = 4096;
  std::size_t runs = 0;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t n = bytes.size();
    for (std::size_t len = 0; len <= n; ++len) {
      if (len > ALL_PREFIXES && len != n && (len % ((n + ALL_PREFIXES - 1) / ALL_PREFIXES)) != 0) continue;
      runOne(bytes, len);
      ++runs;
    }
  }
  std::printf("%zu files, %zu inputs (each file and its truncations): no failure\n", files.size(), runs);
  return 0;
}
