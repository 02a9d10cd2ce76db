#pragma once
#include <gtest/gtest.h>

#include <string>

// EXPECT that `text` contains `part`, printing the whole text when it does not.
#define EXPECT_CONTAINS(text, part)                                     \
  do {                                                                  \
    const std::string kw_text_ = (text), kw_part_ = (part);             \
    EXPECT_NE(kw_text_.find(kw_part_), std::string::npos)               \
        << "expected \"" << kw_part_ << "\" in \"" << kw_text_ << "\""; \
  } while (0)
