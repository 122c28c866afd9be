#include "relief/style.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace relievo {

TEST(Style, NamesRoundTrip) {
  for (Style s : kAllStyles) EXPECT_EQ(parse_style(style_name(s)), s);
  EXPECT_EQ(style_name(Style::bronze), "bronze");
}

TEST(Style, UnknownNameIsAUsageError) {
  EXPECT_THROW(parse_style("marble"), UsageError);
  EXPECT_THROW(parse_style(""), UsageError);
  EXPECT_THROW(parse_style("Oil"), UsageError);
}

TEST(Style, ReliefsStandFiftyTimesHigherThanImpasto) {
  EXPECT_FALSE(is_relief(Style::oil));
  for (Style s : {Style::clay, Style::bronze, Style::stone}) {
    EXPECT_TRUE(is_relief(s));
    EXPECT_NEAR(height_ratio(s) / height_ratio(Style::oil), 50.0f, 1e-3f);
  }
  EXPECT_GT(height_ratio(Style::oil), 0.0f);
}

}  // namespace relievo
