// core/text.h: UTF-8 validity by the rules of RFC 3629 (overlong forms,
// surrogates and code points above U+10FFFF rejected), the printable form
// of messages, CSV quoting, the edit distance and list joining.
#include "core/text.h"

#include <string>

#include <gtest/gtest.h>

namespace tadell {
namespace {

TEST(TextUtf8, WellFormedSequencesOfEveryLengthAreValid) {
  EXPECT_EQ(InvalidUtf8At(""), std::string::npos);
  EXPECT_EQ(InvalidUtf8At("abc"), std::string::npos);
  EXPECT_EQ(InvalidUtf8At("\xc3\xa9"), std::string::npos);          // U+00E9
  EXPECT_EQ(InvalidUtf8At("\xe2\x88\x92"), std::string::npos);      // U+2212 minus
  EXPECT_EQ(InvalidUtf8At("\xf0\x9f\x98\x80"), std::string::npos);  // U+1F600
  EXPECT_EQ(InvalidUtf8At("\xf4\x8f\xbf\xbf"), std::string::npos);  // U+10FFFF
}

TEST(TextUtf8, TheFirstBadByteIsFound) {
  EXPECT_EQ(InvalidUtf8At("ab\xff"), 2u);
  EXPECT_EQ(InvalidUtf8At("\x80"), 0u);              // a lone continuation byte
  EXPECT_EQ(InvalidUtf8At("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(InvalidUtf8At("\xe0\x80\xaf"), 0u);      // overlong, three bytes
  EXPECT_EQ(InvalidUtf8At("\xed\xa0\x80"), 0u);      // a UTF-16 surrogate
  EXPECT_EQ(InvalidUtf8At("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(InvalidUtf8At("x\xe2\x88"), 1u);         // cut short
}

TEST(TextPrintable, EscapesControlAndNonUtf8BytesOnly) {
  EXPECT_EQ(Printable("a\tb"), "a\\x09b");
  EXPECT_EQ(Printable("ab\xff" "c"), "ab\\xffc");
  EXPECT_EQ(Printable("\xe2\x88\x92"), "\xe2\x88\x92");
}

TEST(TextCsv, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(CsvQuote("plain"), "plain");
  EXPECT_EQ(CsvQuote("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvQuote("say \"hi\""), "\"say \"\"hi\"\"\"");
}

TEST(TextEditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("run", "rnu"), 2u);
  EXPECT_EQ(JoinList({"a", "b", "c"}, 2), "a, b, and 1 more");
}

}  // namespace
}  // namespace tadell
