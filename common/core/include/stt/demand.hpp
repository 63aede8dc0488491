// STT_DEMAND(condition): an internal invariant, checked in every build type (the project builds
// Release, where assert() compiles to nothing). A failure is a bug in this code base, not bad
// input: it prints the condition, function, file and line to stderr and aborts. Errors in user
// input (parameters, scenarios) throw std::invalid_argument naming the key instead.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace stt::internal {

[[noreturn]] inline void DemandFailed(const char* condition, const char* function, const char* file,
                                      int line) {
  std::fprintf(stderr, "STT_DEMAND failed: condition '%s' is false in %s() at %s:%d\n", condition,
               function, file, line);
  std::fflush(stderr);
  std::abort();
}

}  // namespace stt::internal

#define STT_DEMAND(condition)                                                  \
  do {                                                                         \
    if (!(condition)) {                                                        \
      ::stt::internal::DemandFailed(#condition, __func__, __FILE__, __LINE__); \
    }                                                                          \
  } while (false)
