/// Every input of the fuzz corpora (tests/fuzz/corpus/<reader>/: the seeds, the inputs that
/// once crashed, hung or exhausted a reader, and what the fuzzers kept) read again: each ends in a
/// result or one error line, and no other exception escapes. Under `./build.sh sanitize` the same
/// test runs with ASan and UBSan.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/fuzz/fuzz_readers.hpp"

namespace kinsim::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(KINSIM_SOURCE_DIR) / "tests/fuzz/corpus";

std::vector<std::uint8_t> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CorpusTest : public ::testing::TestWithParam<NamedReader> {};

TEST_P(CorpusTest, EveryInputEndsInAResultOrOneLine) {
  const NamedReader reader = GetParam();
  std::size_t inputs = 0, errors = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus / reader.corpus)) {
    SCOPED_TRACE(entry.path().string());
    const std::vector<std::uint8_t> bytes = bytes_of(entry.path());
    const std::string error = reader.read(bytes.data(), bytes.size());
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    ++inputs;
    errors += !error.empty();
  }
  // Each corpus holds readable files as well as broken ones.
  EXPECT_GT(inputs, errors);
  EXPECT_GT(errors, 0u);
}

INSTANTIATE_TEST_SUITE_P(Readers, CorpusTest, ::testing::ValuesIn(kReaders),
                         [](const auto& info) { return std::string(info.param.corpus); });

}  // namespace
}  // namespace kinsim::fuzz
