// main() of a fuzz target in a build without libFuzzer (gcc, the release preset): runs
// LLVMFuzzerTestOneInput once on each file named on the command line (a directory: on each file in
// it), so the committed seeds and every crash found (tests/fuzz/regressions/<target>/) are replayed
// by ctest in every build. libFuzzer's own main does the same for file arguments.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
void run_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::printf("Running: %s (%zu bytes)\n", file.c_str(), bytes.size());
  std::fflush(stdout);
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}
}  // namespace

int main(int argc, char** argv) {
  int count = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& entry : std::filesystem::directory_iterator(p))
        if (entry.is_regular_file()) {
          run_file(entry.path());
          ++count;
        }
    } else {
      run_file(p);
      ++count;
    }
  }
  std::printf("Executed %d inputs, no finding\n", count);
  return 0;
}
