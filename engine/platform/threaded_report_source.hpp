#pragma once
// A device's reports taken by a thread of their own, which only reads, stamps and queues them:
// while a slow frame keeps the window's loop away, the reports are still stamped within a few
// milliseconds of when they came (the kernel's hidraw queue holds 64 reports, a quarter of a
// second of a 240 Hz pen, and stamps nothing). The loop drains the queue as it would the device.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/platform/report_source.hpp"

namespace sks::platform {

class ThreadedReportSource final : public ReportSource {
 public:
  // Reads `inner` every `period` until the device is gone or this is destroyed.
  explicit ThreadedReportSource(std::unique_ptr<ReportSource> inner, std::chrono::microseconds period = std::chrono::milliseconds(2));
  ~ThreadedReportSource() override;
  ThreadedReportSource(const ThreadedReportSource&) = delete;
  ThreadedReportSource& operator=(const ThreadedReportSource&) = delete;

  // The reports queued so far (at most `max_reports`); false once the device has gone and its
  // last reports are handed over.
  bool drain(std::vector<TimedReport>& out, std::size_t max_reports) override;
  const std::string& error() const override { return error_; }
  bool send(OutgoingReport kind, std::span<const std::uint8_t> report) override;

  // Most reports kept for the loop: past this the oldest go (a loop stopped for many seconds).
  static constexpr std::size_t max_queued = 8192;

 private:
  void read_until_stopped();

  std::unique_ptr<ReportSource> inner_;
  std::chrono::microseconds period_;
  std::mutex mutex_;  // the inner source and everything below
  std::vector<TimedReport> queue_;
  bool gone_ = false;
  std::string error_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace sks::platform
