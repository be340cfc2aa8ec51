// Programmer-error checks: abort with the operands printed. Never for user input.
#pragma once

#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#define DOGWALK_CHECK(cond)                                                        \
  do {                                                                             \
    if (!(cond)) {                                                                 \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                \
    }                                                                              \
  } while (0)

#define DOGWALK_CHECK_OP(a, op, b)                                                    \
  do {                                                                                \
    auto&& check_a_ = (a);                                                            \
    auto&& check_b_ = (b);                                                            \
    if (!(check_a_ op check_b_)) {                                                    \
      std::fputs(fmt::format("{}:{}: check failed: {} {} {} ({} vs {})\n", __FILE__, \
                             __LINE__, #a, #op, #b, check_a_, check_b_)               \
                     .c_str(),                                                        \
                 stderr);                                                             \
      std::abort();                                                                   \
    }                                                                                 \
  } while (0)

#define DOGWALK_CHECK_EQ(a, b) DOGWALK_CHECK_OP(a, ==, b)
#define DOGWALK_CHECK_LE(a, b) DOGWALK_CHECK_OP(a, <=, b)
#define DOGWALK_CHECK_LT(a, b) DOGWALK_CHECK_OP(a, <, b)
#define DOGWALK_CHECK_GE(a, b) DOGWALK_CHECK_OP(a, >=, b)
