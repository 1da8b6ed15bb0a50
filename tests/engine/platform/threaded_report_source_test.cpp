#include "engine/platform/threaded_report_source.hpp"

#include <chrono>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "engine/platform/host_clock.hpp"

namespace sks::platform {
namespace {

// A device that has one new report each time it is read, stamped then (as HidReader stamps), and
// goes away after `lasts` reads.
class ArrivingReports final : public ReportSource {
 public:
  explicit ArrivingReports(int lasts = 1 << 30) : lasts_(lasts) {}
  bool drain(std::vector<TimedReport>& out, std::size_t) override {
    if (reads_++ >= lasts_) {
      error_ = "unplugged";
      return false;
    }
    out.push_back({steady_clock_us(), {1, static_cast<std::uint8_t>(reads_)}});
    return true;
  }
  const std::string& error() const override { return error_; }
  bool send(OutgoingReport, std::span<const std::uint8_t> report) override {
    sent_ = report.size();
    return true;
  }
  std::size_t sent_ = 0;

 private:
  int lasts_;
  int reads_ = 0;
  std::string error_;
};

TEST(ThreadedReportSource, ReportsAreStampedAsTheyComeWhileTheLoopIsAway) {
  ThreadedReportSource source(std::make_unique<ArrivingReports>());
  std::this_thread::sleep_for(std::chrono::milliseconds(120));  // a slow frame
  std::vector<TimedReport> reports;
  ASSERT_TRUE(source.drain(reports, 4096));
  ASSERT_GE(reports.size(), 10u);
  EXPECT_GE(reports.back().time_us - reports.front().time_us, 60'000u) << "spread over the frame, not bunched at its end";
  for (std::size_t i = 1; i < reports.size(); ++i) EXPECT_GE(reports[i].time_us, reports[i - 1].time_us);
}

TEST(ThreadedReportSource, AGoneDeviceHandsOverItsLastReportsThenSaysWhy) {
  ThreadedReportSource source(std::make_unique<ArrivingReports>(3));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::vector<TimedReport> reports;
  EXPECT_FALSE(source.drain(reports, 4096));
  EXPECT_EQ(reports.size(), 3u);
  EXPECT_EQ(source.error(), "unplugged");
}

TEST(ThreadedReportSource, AModeSwitchGoesToTheDevice) {
  auto inner = std::make_unique<ArrivingReports>();
  ArrivingReports& device = *inner;
  ThreadedReportSource source(std::move(inner));
  const std::uint8_t report[] = {2, 0x02, 0x02};
  EXPECT_TRUE(source.send(ReportSource::OutgoingReport::feature, report));
  EXPECT_EQ(device.sent_, 3u);
}

}  // namespace
}  // namespace sks::platform
