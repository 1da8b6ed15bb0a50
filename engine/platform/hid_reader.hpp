#pragma once
// Reads one HID device's input reports without ever blocking the tick: the device is opened
// non-blocking and drain() takes whatever is waiting (hid_read_timeout with 0 ms), stamping each
// report with the host clock it was given at the moment it was read.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/platform/host_clock.hpp"
#include "engine/platform/report_source.hpp"

struct hid_device_;

namespace sks::platform {

// Opening failed; what() names the path and why, with what to do about a permission refusal.
class HidOpenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HidReader final : public ReportSource {
 public:
  // Throws HidOpenError.
  HidReader(const std::string& path, HostClock clock);
  ~HidReader();
  HidReader(const HidReader&) = delete;
  HidReader& operator=(const HidReader&) = delete;

  // Appends every report waiting (at most `max_reports`). False once the device has gone
  // (unplugged, or a read error, in error()); the reader is closed then and stays so.
  bool drain(std::vector<TimedReport>& out, std::size_t max_reports = 4096) override;

  const std::string& path() const { return path_; }
  const std::string& error() const override { return error_; }
  bool send(OutgoingReport kind, std::span<const std::uint8_t> report) override;

 private:
  std::string path_;
  HostClock clock_;
  hid_device_* device_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  std::string error_;
};

}  // namespace sks::platform
