// libFuzzer target for sequence.json, what encode, verify and --skip-existing read (fuzz_entry.h).
// Built only with -DFLYTHROUGH_FUZZ=ON under clang; scripts/run-fuzzers.sh runs it.
//
//   build-fuzz/fuzz/sequence_fuzzer -max_total_time=60 corpus/
#include "fuzz/fuzz_entry.h"

#include <cstdio>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const flythrough::fuzz::Verdict verdict = flythrough::fuzz::check_sequence_input({data, size});
  if (!verdict.ok()) {
    std::fprintf(stderr, "sequence_fuzzer: %s\n", verdict.problem.c_str());
    __builtin_trap();  // a finding: libFuzzer saves the input as crash-<sha1>
  }
  return 0;
}
