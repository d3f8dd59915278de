// TopicSeries: one logged PX4 topic instance as a time series for resampling: its samples in time
// order (samples without a timestamp dropped; for a sensor or estimate stream, those off the
// topic's timeline too: timeline.hpp), columns by name, and a forward-only cursor that says which
// sample is the latest at a tick and whether it is new since the last tick. Host only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "host_tools/importers/ulog_reader.hpp"

namespace rvp::importers {

class TopicSeries {
 public:
  TopicSeries() = default;
  explicit TopicSeries(const UlogTopic* topic) : TopicSeries(topic, false) {}
  // timeline: first drop the samples whose timestamp is off the topic's timeline (a damaged time,
  // judged in file order: timeline.hpp). For streams logged at a rate; an event topic's samples
  // come when something happens and have no rate to judge them by.
  TopicSeries(const UlogTopic* topic, bool timeline);

  bool present() const { return topic_ != nullptr && !order_.empty(); }
  size_t size() const { return order_.size(); }
  uint64_t t_us(size_t i) const { return topic_->samples[order_[i]].t_us; }
  int col(const std::string& leaf) const { return topic_ == nullptr ? -1 : topic_->column(leaf); }
  // Value of column `c` in sample i; NaN if c < 0.
  double at(size_t i, int c) const;
  const std::string& name() const { return name_; }
  // Median sample rate (0 with fewer than 2 samples): the rate the log was written at.
  double median_rate_hz() const;
  // Samples dropped as off the timeline, and the timestamp of the first of them (in file order).
  size_t off_timeline() const { return off_timeline_; }
  uint64_t first_off_timeline_us() const { return first_off_timeline_us_; }

 private:
  const UlogTopic* topic_ = nullptr;
  std::string name_;
  std::vector<size_t> order_;  // indices into topic_->samples, by time (stable)
  size_t off_timeline_ = 0;
  uint64_t first_off_timeline_us_ = 0;
};

// Zero-order hold over a TopicSeries at increasing tick times.
class HoldCursor {
 public:
  // Moves to `t_us`; true if a sample newer than at the previous call arrived.
  bool advance(const TopicSeries& s, uint64_t t_us) {
    const size_t before = n_;
    while (n_ < s.size() && s.t_us(n_) <= t_us) ++n_;
    return n_ > before;
  }
  bool any() const { return n_ > 0; }
  size_t latest() const { return n_ - 1; }  // only when any()
  size_t count() const { return n_; }       // samples at or before the current time

 private:
  size_t n_ = 0;
};

}  // namespace rvp::importers
