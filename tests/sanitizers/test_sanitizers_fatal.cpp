// Each kind of report the asan suite relies on must kill the process: UBSan (undefined
// behavior), ASan (memory errors) and LeakSanitizer (leaks).
#include <gtest/gtest.h>
#include <sanitizer/lsan_interface.h>

#include <climits>
#include <cstdlib>

namespace {

// volatile: the compiler must not fold the undefined operations away, nor drop an unused
// result together with its check.
volatile int kMaxInt = INT_MAX;
volatile int kOne = 1;
volatile int observed = 0;

void overflowSignedAdd() {
  observed = kMaxInt + kOne;
}

// Use after free rather than an overflow: UBSan's object-size check reports that one first.
void readFreedBlock() {
  int* block = new int[8]();
  delete[] block;
  observed = block[kOne];
}

// Each block's only pointer is overwritten by the next one; a stack slot or register may still
// hold the last, but the others are certainly unreachable.
void* volatile lastBlock = nullptr;

void leakAndCheck() {
  for (int i = 0; i < 100; ++i) lastBlock = std::malloc(1234);
  __lsan_do_leak_check();
}

TEST(SanitizersFatal, UndefinedBehaviorEndsTheProcess) {
  EXPECT_DEATH(overflowSignedAdd(), "runtime error: signed integer overflow");
}

TEST(SanitizersFatal, UseAfterFreeEndsTheProcess) {
  EXPECT_DEATH(readFreedBlock(), "heap-use-after-free");
}

TEST(SanitizersFatal, LeakEndsTheProcess) {
  EXPECT_DEATH(leakAndCheck(), "detected memory leaks");
}

}  // namespace
