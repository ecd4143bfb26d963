// The binary frame layout the dashboard reads (frame_encoding.hpp): header fields, the arrays
// in their order, subsampling to a budget, the phase array only for two-phase frames.
#include "sph/server/frame_encoding.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace sph::server {
namespace {

Frame frame(std::size_t n, bool phased) {
  Frame f;
  f.time = 1.25;
  f.n = n;
  for (std::size_t i = 0; i < n; ++i) {
    f.pos.insert(f.pos.end(), {double(i), 2.0 * double(i), -1.0});
    f.vel.insert(f.vel.end(), {3.0f, 4.0f, 0.0f});
    f.rho.push_back(1000.0f + float(i));
    f.pressure.push_back(float(i) * 10.0f);
    f.kind.push_back(i % 3 == 0 ? 0 : 1);
    if (phased) f.phase.push_back(int(i % 2));
  }
  return f;
}

template <class T>
T at(const std::string& s, std::size_t offset) {
  T v;
  std::memcpy(&v, s.data() + offset, sizeof v);
  return v;
}

TEST(FrameEncoding, HeaderAndArraysInTheirOrder) {
  const auto s = encode_frame(frame(5, true), 0, 7, 42);
  const std::size_t n = 5;
  ASSERT_EQ(s.size(), kFrameHeaderBytes + 24 * n + 12) << "10 int8 values padded to 12 bytes";
  EXPECT_EQ(s.substr(0, 4), "SPHF");
  EXPECT_EQ(at<std::uint32_t>(s, 4), kFrameFormatVersion);
  EXPECT_EQ(at<std::uint32_t>(s, 8), n);
  EXPECT_EQ(at<std::uint32_t>(s, 12), n);
  EXPECT_EQ(at<double>(s, 16), 1.25);
  EXPECT_EQ(at<std::int64_t>(s, 24), 7);
  EXPECT_EQ(at<std::int64_t>(s, 32), 42);
  EXPECT_EQ(at<std::uint32_t>(s, 40), 1u) << "a phase array follows";
  const std::size_t pos = 48, speed = pos + 12 * n, pressure = speed + 4 * n, density = pressure + 4 * n,
                    kind = density + 4 * n, phase = kind + n;
  EXPECT_EQ(at<float>(s, pos + 12 * 3 + 4), 6.0f) << "particle 3's y";
  EXPECT_EQ(at<float>(s, pos + 12 * 3 + 8), -1.0f) << "particle 3's z";
  EXPECT_EQ(at<float>(s, speed + 4 * 2), 5.0f) << "|(3, 4, 0)|";
  EXPECT_EQ(at<float>(s, pressure + 4 * 4), 40.0f);
  EXPECT_EQ(at<float>(s, density + 4 * 1), 1001.0f);
  EXPECT_EQ(at<std::int8_t>(s, kind + 3), 0) << "particle 3 is a wall";
  EXPECT_EQ(at<std::int8_t>(s, kind + 4), 1);
  EXPECT_EQ(at<std::int8_t>(s, phase + 3), 1);
}

TEST(FrameEncoding, SubsampledToTheBudgetWithoutPhaseForOneFluid) {
  const auto s = encode_frame(frame(1000, false), 300, 0, 0);
  const std::uint32_t n = at<std::uint32_t>(s, 8);
  EXPECT_EQ(n, 250u) << "every 4th particle: the least stride within 300";
  EXPECT_EQ(at<std::uint32_t>(s, 12), 1000u);
  EXPECT_EQ(at<std::uint32_t>(s, 40), 0u);
  EXPECT_EQ(s.size(), kFrameHeaderBytes + 24 * std::size_t(n) + 252);
  EXPECT_EQ(at<float>(s, 48 + 12 * 1), 4.0f) << "the second kept particle is particle 4";
}

TEST(FrameEncoding, AnEmptyFrameIsTheHeaderAlone) {
  const auto s = encode_frame(Frame{}, 100, 0, 0);
  EXPECT_EQ(s.size(), kFrameHeaderBytes);
  EXPECT_EQ(at<std::uint32_t>(s, 8), 0u);
}

}  // namespace
}  // namespace sph::server
