#pragma once
// A JUnit XML report of verified journals, as CI systems read them: one test case per journal,
// a failure for a divergence or damage (naming the first divergent tick and component), an error
// for a file that could not be read.

#include <string>
#include <vector>

#include "game/verify_corpus.hpp"

namespace sks::game {

std::string junit_report(const std::vector<JournalVerdict>& verdicts, double seconds);

// Text as XML attribute or element content: & < > " ' escaped, and characters XML 1.0 cannot hold
// (control characters other than tab and line ends) as U+FFFD.
std::string xml_escaped(const std::string& text);

}  // namespace sks::game
