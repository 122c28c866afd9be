// printable: control bytes and broken UTF-8 become \xNN; printable ASCII and valid UTF-8 stay.
#include "core/printable.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace relievo {
namespace {

TEST(Printable, EscapesControlBytesAndKeepsText) {
  EXPECT_EQ(printable("plain text, 1\\2"), "plain text, 1\\2");
  EXPECT_EQ(printable("a\rb\nc\td\x1b[0m\x7f"), "a\\x0Db\\x0Ac\\x09d\\x1B[0m\\x7F");
  EXPECT_EQ(printable(std::string("nul\0byte", 8)), "nul\\x00byte");
}

TEST(Printable, KeepsValidUtf8AndEscapesInvalidSequences) {
  EXPECT_EQ(printable("Stra\xc3\x9f"
                      "e \xe2\x82\xac \xf0\x9f\x98\x80"),
            "Stra\xc3\x9f"
            "e \xe2\x82\xac \xf0\x9f\x98\x80");
  EXPECT_EQ(printable("\xff\xfe"), "\\xFF\\xFE");
  EXPECT_EQ(printable("\xc0\xaf"), "\\xC0\\xAF");           // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xED\\xA0\\x80");  // a UTF-16 surrogate
  EXPECT_EQ(printable("\xc2\x9b"), "\\xC2\\x9B");           // C1 control (CSI)
  EXPECT_EQ(printable("cut \xe2\x82"), "cut \\xE2\\x82");   // truncated sequence
}

TEST(Printable, IsIdempotent) {
  const std::string once = printable("x\r\xff\xc3\x9f");
  EXPECT_EQ(printable(once), once);
}

TEST(Printable, ExcerptCutsLongTokensOnCharacterBoundaries) {
  EXPECT_EQ(printable_excerpt("short"), "short");
  EXPECT_EQ(printable_excerpt(std::string(100, 'a'), 10), std::string(10, 'a') + "...");
  EXPECT_EQ(printable_excerpt("ab\xc3\x9f", 3), "ab...");  // the two-byte character is not split
}

TEST(Printable, ErrorMessagesArePrintable) {
  const InputError error("model\r.obj", "token '\x1b]0;title\x07'");
  EXPECT_STREQ(error.what(), "model\\x0D.obj: token '\\x1B]0;title\\x07'");
}

}  // namespace
}  // namespace relievo
