// TopicSeries (see px4_series.hpp).
#include "host_tools/importers/px4_series.hpp"

#include <algorithm>
#include <cmath>

#include "host_tools/importers/timeline.hpp"

namespace rvp::importers {

TopicSeries::TopicSeries(const UlogTopic* topic, bool timeline) : topic_(topic) {
  if (topic == nullptr) return;
  name_ = topic->name;
  for (size_t i = 0; i < topic->samples.size(); ++i) {
    // A zero timestamp is an uninitialised uORB message, not a reading at boot.
    if (topic->samples[i].t_us != 0) order_.push_back(i);
  }
  if (timeline) {
    // In file order, before sorting: a damaged time sorted among the others would no longer be a
    // jump away from its neighbours and back.
    const TimelineCut cut =
        cut_to_timeline(order_.size(), [&](size_t k) { return topic->samples[order_[k]].t_us; });
    if (cut.dropped > 0) {
      off_timeline_ = cut.dropped;
      first_off_timeline_us_ = topic->samples[order_[cut.first_dropped]].t_us;
      size_t out = 0;
      for (size_t k = 0; k < order_.size(); ++k) {
        if (cut.keep[k]) order_[out++] = order_[k];
      }
      order_.resize(out);
    }
  }
  std::stable_sort(order_.begin(), order_.end(),
                   [topic](size_t a, size_t b) { return topic->samples[a].t_us < topic->samples[b].t_us; });
}

double TopicSeries::at(size_t i, int c) const {
  if (c < 0) return std::nan("");
  return topic_->samples[order_[i]].values[static_cast<size_t>(c)];
}

double TopicSeries::median_rate_hz() const {
  if (order_.size() < 2) return 0.0;
  std::vector<uint64_t> dt;
  dt.reserve(order_.size() - 1);
  for (size_t i = 1; i < order_.size(); ++i) dt.push_back(t_us(i) - t_us(i - 1));
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  const uint64_t mid = dt[dt.size() / 2];
  return mid == 0 ? 0.0 : 1e6 / static_cast<double>(mid);
}

}  // namespace rvp::importers
