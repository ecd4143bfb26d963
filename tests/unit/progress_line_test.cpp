// sphctl's progress bar fits the terminal: never wider than it, the bar and the less needed
// numbers given up as it narrows, the percentage, time and ETA always there.
#include <gtest/gtest.h>

#include "progress_display.hpp"

namespace {

sph::Progress sample() {
  sph::Progress p;
  p.time = 0.4321;
  p.end_time = 1;
  p.step = 123456;
  p.dt = 2.5e-5;
  p.dt_limit = "acoustic";
  p.particle_steps_per_s = 4.7e6;
  p.eta_s = 3725;
  return p;
}

TEST(ProgressLine, FitsEveryWidthAndKeepsTheEssentials) {
  for (int columns : {200, 120, 80, 60, 40, 30}) {
    const std::string line = sph::cli::fit_progress_line(sample(), columns);
    EXPECT_LE(int(line.size()), std::max(20, columns - 1)) << columns << ": " << line;
    EXPECT_NE(line.find("43.2%"), std::string::npos) << columns << ": " << line;
    if (columns >= 40) EXPECT_NE(line.find("ETA 1h02m"), std::string::npos) << columns << ": " << line;
  }
  const std::string wide = sph::cli::fit_progress_line(sample(), 200);
  EXPECT_NE(wide.find("p-steps/s"), std::string::npos);
  EXPECT_NE(wide.find("[#"), std::string::npos);
  const std::string narrow = sph::cli::fit_progress_line(sample(), 40);
  EXPECT_EQ(narrow.find("p-steps/s"), std::string::npos) << "dropped first";
}

}  // namespace
