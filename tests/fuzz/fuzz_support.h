// What every fuzz target shares. FUZZ_CHECK: a property the target asserts;
// a violation prints the condition and aborts, which libFuzzer reports as a
// crash with the input that caused it (saved as crash-<sha1>).
// SWINGPLATE_FUZZ_QUIET_PROTOBUF: libprotobuf's log lines (one per invalid
// UTF-8 string parsed) would drown libFuzzer's output; the targets discard
// them from LLVMFuzzerInitialize.
//
// Thread safety: fuzz targets run single-threaded.
#pragma once

#include <google/protobuf/stubs/logging.h>

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(condition)                                                                 \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      std::fprintf(stderr, "%s:%d: FUZZ_CHECK failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                           \
    }                                                                                         \
  } while (false)

#define SWINGPLATE_FUZZ_QUIET_PROTOBUF()                                 \
  extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) { \
    google::protobuf::SetLogHandler(nullptr);                            \
    return 0;                                                            \
  }
