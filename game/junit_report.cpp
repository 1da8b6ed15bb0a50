#include "game/junit_report.hpp"

#include <algorithm>
#include <cstdio>

namespace sks::game {

std::string xml_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') out += "\xEF\xBF\xBD";
        else out += c;
    }
  }
  return out;
}

namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

// The element inside a test case that says what went wrong, or nothing for a pass.
std::string fault_element(const JournalVerdict& verdict) {
  using Outcome = JournalVerdict::Outcome;
  if (verdict.outcome == Outcome::passed) return {};
  const std::string message = xml_escaped(verdict.message);
  if (verdict.outcome == Outcome::unreadable)
    return "      <error type=\"unreadable\" message=\"" + message + "\">" + message + "</error>\n";
  const std::string type = verdict.outcome == Outcome::diverged ? "diverged" : "damaged";
  return "      <failure type=\"" + type + "\" message=\"" + message + "\">" + message + "\nverified " +
         std::to_string(verdict.ticks_verified) + " ticks before it</failure>\n";
}

}  // namespace

std::string junit_report(const std::vector<JournalVerdict>& verdicts, double seconds) {
  using Outcome = JournalVerdict::Outcome;
  const auto count = [&](auto match) { return std::to_string(std::count_if(verdicts.begin(), verdicts.end(), match)); };
  const std::string failures =
      count([](const JournalVerdict& v) { return v.outcome == Outcome::diverged || v.outcome == Outcome::damaged; });
  const std::string errors = count([](const JournalVerdict& v) { return v.outcome == Outcome::unreadable; });
  const std::string totals = "tests=\"" + std::to_string(verdicts.size()) + "\" failures=\"" + failures + "\" errors=\"" +
                             errors + "\" time=\"" + seconds_text(seconds) + "\"";
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"sketchstage verify\" " + totals +
                    ">\n  <testsuite name=\"sketchstage verify\" " + totals + ">\n";
  for (const JournalVerdict& verdict : verdicts) {
    const std::string name = xml_escaped(verdict.path.generic_string());
    const std::string head = "    <testcase classname=\"sketchstage.verify\" name=\"" + name + "\" file=\"" + name +
                             "\" time=\"" + seconds_text(verdict.seconds) + "\"";
    const std::string fault = fault_element(verdict);
    xml += fault.empty() ? head + "/>\n" : head + ">\n" + fault + "    </testcase>\n";
  }
  return xml + "  </testsuite>\n</testsuites>\n";
}

}  // namespace sks::game
