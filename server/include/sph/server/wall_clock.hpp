#pragma once
// Wall-clock instants as the API records them (Job.submit_time, start_time, end_time).
#include <google/protobuf/timestamp.pb.h>
#include <google/protobuf/util/time_util.h>

#include <chrono>

namespace sph::server {

// From the system clock in nanoseconds (protobuf's own GetCurrentTime keeps whole seconds here,
// and jobs submitted within one second must still sort).
inline google::protobuf::Timestamp timestamp_now() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch());
  return google::protobuf::util::TimeUtil::NanosecondsToTimestamp(ns.count());
}

}  // namespace sph::server
