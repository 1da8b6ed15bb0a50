#include "game/junit_report.hpp"

#include <gtest/gtest.h>

namespace sks::game {
namespace {

using Outcome = JournalVerdict::Outcome;

JournalVerdict verdict(const char* path, Outcome outcome, const char* message = "") {
  JournalVerdict v;
  v.path = path;
  v.outcome = outcome;
  v.message = message;
  v.ticks_verified = 12;
  v.seconds = 0.25;
  return v;
}

TEST(JunitReport, OneTestCaseAJournalWithFailuresAndErrorsCounted) {
  const std::string xml = junit_report({verdict("a.ssrec", Outcome::passed),
                                        verdict("b.ssrec", Outcome::diverged, "b.ssrec: tick 12 differs; component Stroke"),
                                        verdict("c.ssrec", Outcome::damaged, "c.ssrec: damaged from byte 9"),
                                        verdict("d.ssrec", Outcome::unreadable, "d.ssrec: bad magic")},
                                       1.5);
  EXPECT_TRUE(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites")) << xml;
  EXPECT_NE(xml.find("tests=\"4\" failures=\"2\" errors=\"1\" time=\"1.500\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"sketchstage.verify\" name=\"a.ssrec\" file=\"a.ssrec\" time=\"0.250\"/>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure type=\"diverged\" message=\"b.ssrec: tick 12 differs; component Stroke\">"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure type=\"damaged\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<error type=\"unreadable\" message=\"d.ssrec: bad magic\">"), std::string::npos) << xml;
  EXPECT_TRUE(xml.ends_with("</testsuites>\n")) << xml;
}

TEST(JunitReport, NamesAndMessagesAreEscaped) {
  EXPECT_EQ(xml_escaped("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(xml_escaped(std::string("x\x01y\tz\n", 6)), "x\xEF\xBF\xBDy\tz\n");
  const std::string xml = junit_report({verdict("odd<&>.ssrec", Outcome::unreadable, "odd<&>.ssrec: \"quoted\"")}, 0);
  EXPECT_EQ(xml.find("odd<&>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"odd&lt;&amp;&gt;.ssrec\""), std::string::npos) << xml;
}

}  // namespace
}  // namespace sks::game
