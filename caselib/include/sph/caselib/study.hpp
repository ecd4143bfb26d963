#pragma once
// A resolution (or any one-parameter) study: one case run at several values of one field, each
// run's error against its reference and its wall time side by side, with the observed order of
// convergence. A first-class operation: `sphctl study` runs it here, and the service will queue
// the same points as a sweep.
#include <string>
#include <vector>

#include "sph/driver/run.hpp"
#include "sph/v1/case.pb.h"

namespace sph::caselib {

struct StudyOptions {
  std::string parameter = "particle_spacing";  // the field varied (a --set path)
  std::vector<std::string> values;             // as a user writes them, at least 2
  std::string error;                           // the summary error compared, e.g. "velocity_rel_l2"
  std::string out_dir;                         // study.csv, study.svg, and one folder per point
  RunOptions run;                              // device, threads, cancel (out_dir is per point)
};

struct StudyPoint {
  std::string value;
  double parameter = 0;  // the value as a number
  RunSummary summary;
  double error = 0;
};

struct StudyResult {
  std::vector<StudyPoint> points;
  // Least-squares slopes over the completed points: log(error) against log(parameter) (the
  // observed order of convergence when the parameter is particle_spacing), and log(error)
  // against log(wall time) (what accuracy costs).
  double order = 0;
  double error_per_wall_slope = 0;
  std::string csv_path, svg_path;
};

// Runs every point (in order, each to its end), then writes study.csv and study.svg. Throws
// CaseError for a bad base case, a bad value or an error name the reference does not give.
StudyResult run_study(const v1::CaseSpec& base, const StudyOptions& opt, RunObserver* obs = nullptr);

// The files alone (the daemon writes them from a finished sweep).
void write_study_csv(const StudyResult& r, const StudyOptions& opt, const std::string& path);
void write_study_svg(const StudyResult& r, const StudyOptions& opt, const std::string& case_name,
                     const std::string& path);

// Least-squares slope of y against x (both already logged); 0 with fewer than two points.
double fit_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sph::caselib
