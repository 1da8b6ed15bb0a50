#pragma once
// Where a device's input reports come from, drained without blocking: a hidraw node
// (hid_reader.hpp) or, in tests, a recorded capture played against the clock.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sks::platform {

struct TimedReport {
  std::uint64_t time_us = 0;
  std::vector<std::uint8_t> bytes;  // the report ID first when the device uses IDs
};

class ReportSource {
 public:
  virtual ~ReportSource() = default;
  // Appends every report waiting (at most `max_reports`). False once the device has gone, with
  // error() saying why.
  virtual bool drain(std::vector<TimedReport>& out, std::size_t max_reports) = 0;
  virtual const std::string& error() const = 0;

  // Sends a report to the device (the report ID first): a feature report, or an output report.
  // False, with error() saying why, when the device refuses it.
  enum class OutgoingReport : std::uint8_t { feature, output };
  virtual bool send(OutgoingReport kind, std::span<const std::uint8_t> report) = 0;
};

}  // namespace sks::platform
