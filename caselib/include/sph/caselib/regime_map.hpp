#pragma once
// A flow-pattern map: one point per job of a sweep over two velocities (or any two fields),
// coloured by the regime its run ended in. The classic way engineers read a duct's regimes
// (Trallero 1995 for oil–water; Mandhane 1974 for gas–liquid).
#include <array>
#include <string>
#include <vector>

namespace sph::caselib {

struct RegimePoint {
  double x = 0, y = 0;     // the two swept fields' values
  std::string job_id;
  std::string state;       // completed, failed, cancelled, ...
  std::string regime;      // a label of flow_regime.hpp, "" when the run gave none
  std::string reason;      // the rule that decided it
};

struct RegimeMapAxes {
  std::string x_path, y_path;  // the fields, as overrides name them
  std::string x_label, y_label;
  bool log_scale = true;       // velocities span decades on a flow-pattern map
};

// A published map's transition lines, in the sweep's two fields and units: the file the
// dashboard's "Compare with a published map" takes,
//   {"name": "Trallero 1995, Fig. 4.3", "lines": [{"label": "ST → ST&MI", "points": [[x, y], ...]}]}
struct ReferenceMap {
  struct Line {
    std::string label;
    std::vector<std::array<double, 2>> points;
  };
  std::string name;
  std::vector<Line> lines;
};
// Throws CaseError naming the field (lines[k].points[j], ...) and why.
ReferenceMap read_reference_map(const std::string& path);

void write_regime_map_csv(const std::vector<RegimePoint>& points, const RegimeMapAxes& axes, const std::string& path);
// Log-log (or linear) axes, one marker per point, a legend of the regimes present; failed or
// unlabelled runs drawn hollow; a reference map's lines dashed beneath them, each labelled.
void write_regime_map_svg(const std::vector<RegimePoint>& points, const RegimeMapAxes& axes, const std::string& title,
                          const std::string& path, const ReferenceMap* reference = nullptr);

// The colour of each label on the map (fixed, so maps compare).
std::string regime_colour(const std::string& regime);

}  // namespace sph::caselib
