// longest_silence (host_tools/logfile): the hole `rvplayer log stats` names, which a replay
// would otherwise tick through (and refuses past 6 h).
#include <gtest/gtest.h>

#include <vector>

#include "host_tools/logfile/log_file.hpp"

namespace rvp::logfile {
namespace {

LogFile log_at(const std::vector<uint64_t>& t_us) {
  LogFile f;
  for (uint64_t t : t_us) {
    LogEntry e;
    e.t_us = t;
    f.records.push_back(e);
  }
  return f;
}

TEST(LongestSilence, NamesTheLongestHoleAndWhereItStarts) {
  const LogSilence s = longest_silence(log_at({0, 500000, 1000000, 1000000, 9000000, 9500000, 10000000}));
  EXPECT_EQ(s.length_us, 8000000u);
  EXPECT_EQ(s.after_us, 1000000u);
}

TEST(LongestSilence, IsZeroForFewerThanTwoRecords) {
  EXPECT_EQ(longest_silence(log_at({})).length_us, 0u);
  EXPECT_EQ(longest_silence(log_at({42})).length_us, 0u);
  EXPECT_EQ(longest_silence(log_at({7, 7})).length_us, 0u);
}

}  // namespace
}  // namespace rvp::logfile
