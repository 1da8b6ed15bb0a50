#include "engine/platform/hid_reader.hpp"

#include <hidapi/hidapi.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

#include "engine/platform/wide_text.hpp"

namespace sks::platform {

namespace {

// The kernel's HID_MAX_BUFFER_SIZE: no report is longer.
constexpr std::size_t max_report_bytes = 16384;

}  // namespace

HidReader::HidReader(const std::string& path, HostClock clock) : path_(path), clock_(std::move(clock)), buffer_(max_report_bytes) {
  if (hid_init() != 0) throw HidOpenError("hidapi: cannot start: " + utf8_from_wide(hid_error(nullptr)));
  device_ = hid_open_path(path.c_str());
  if (device_ == nullptr) {
    // hidapi's message does not survive as errno; ask the node itself what is wrong.
    if (::access(path.c_str(), F_OK) != 0)
      throw HidOpenError("cannot open " + path + ": no such device (is it plugged in? `sketchstage hid list` shows what is there)");
    if (::access(path.c_str(), R_OK | W_OK) != 0 && errno == EACCES)
      throw HidOpenError("cannot open " + path + ": permission denied (hidraw nodes belong to root: add a udev rule, see docs/hid.md)");
    throw HidOpenError("cannot open " + path + ": " + utf8_from_wide(hid_error(nullptr)));
  }
  if (hid_set_nonblocking(device_, 1) != 0) {
    const std::string why = utf8_from_wide(hid_error(device_));
    hid_close(device_);
    device_ = nullptr;
    throw HidOpenError("cannot make " + path + " non-blocking: " + why);
  }
}

HidReader::~HidReader() {
  if (device_ != nullptr) hid_close(device_);
}

bool HidReader::drain(std::vector<TimedReport>& out, std::size_t max_reports) {
  if (device_ == nullptr) return false;
  for (std::size_t n = 0; n < max_reports; ++n) {
    const int got = hid_read_timeout(device_, buffer_.data(), buffer_.size(), 0);
    if (got == 0) return true;
    if (got < 0) {
      error_ = path_ + ": " + utf8_from_wide(hid_error(device_));
      hid_close(device_);
      device_ = nullptr;
      return false;
    }
    TimedReport report;
    report.time_us = clock_();
    report.bytes.assign(buffer_.begin(), buffer_.begin() + got);
    out.push_back(std::move(report));
  }
  return true;
}

bool HidReader::send(OutgoingReport kind, std::span<const std::uint8_t> report) {
  if (device_ == nullptr) return false;
  const int sent = kind == OutgoingReport::feature ? hid_send_feature_report(device_, report.data(), report.size())
                                                   : hid_write(device_, report.data(), report.size());
  if (sent >= 0) return true;
  error_ = path_ + ": the device refused the " + (kind == OutgoingReport::feature ? "feature" : "output") +
           " report: " + utf8_from_wide(hid_error(device_));
  return false;
}

}  // namespace sks::platform
