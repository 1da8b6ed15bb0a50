#include "engine/platform/threaded_report_source.hpp"

#include <algorithm>

namespace sks::platform {

ThreadedReportSource::ThreadedReportSource(std::unique_ptr<ReportSource> inner, std::chrono::microseconds period)
    : inner_(std::move(inner)), period_(period), thread_([this] { read_until_stopped(); }) {}

ThreadedReportSource::~ThreadedReportSource() {
  stop_ = true;
  thread_.join();
}

void ThreadedReportSource::read_until_stopped() {
  std::vector<TimedReport> batch;
  while (!stop_) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      batch.clear();
      const bool present = inner_->drain(batch, max_queued);
      for (TimedReport& r : batch) queue_.push_back(std::move(r));
      if (queue_.size() > max_queued) queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(queue_.size() - max_queued));
      if (!present) {
        gone_ = true;
        error_ = inner_->error();
        return;
      }
    }
    std::this_thread::sleep_for(period_);
  }
}

bool ThreadedReportSource::drain(std::vector<TimedReport>& out, std::size_t max_reports) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t n = std::min(max_reports, queue_.size());
  for (std::size_t i = 0; i < n; ++i) out.push_back(std::move(queue_[i]));
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
  return !(gone_ && queue_.empty());
}

bool ThreadedReportSource::send(OutgoingReport kind, std::span<const std::uint8_t> report) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (gone_) return false;
  const bool sent = inner_->send(kind, report);
  if (!sent) error_ = inner_->error();
  return sent;
}

}  // namespace sks::platform
