#pragma once
// Broken internal invariants abort loudly with file, line and message; user-input errors never use this.
#include <cstdio>
#include <cstdlib>

#define SKYWEAVE_ASSERT(cond, msg)                                                        \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "skyweave: internal error at %s:%d: %s (%s)\n", __FILE__,      \
                   __LINE__, msg, #cond);                                                 \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)
