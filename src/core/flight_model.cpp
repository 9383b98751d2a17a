#include "driftlab/core/flight_model.h"

namespace driftlab {

const std::vector<ImuGradePreset>& ImuGrades() {
  // Typical datasheet values of each class (docs/flight_model.md names the parts):
  //   navigation: ring-laser / fibre-optic navigation grade (bias <= 0.01 deg/h, 25 ug)
  //   tactical:   tactical FOG / high-end MEMS (bias 1-10 deg/h, ARW 0.1-0.2 deg/sqrt(h), 1 mg)
  //   industrial: industrial MEMS IMUs (turn-on bias ~0.05 deg/s, ARW 0.2-0.3, 3 mg)
  //   mems:       consumer / autopilot MEMS (turn-on bias 1-3 deg/s, ARW 0.3, 50 mg)
  static const std::vector<ImuGradePreset> grades = {
      {"navigation", 0.002, 0.005, 0.01, 2.5e-4},
      {"tactical", 0.15, 0.06, 10.0, 0.01},
      {"industrial", 0.3, 0.1, 200.0, 0.03},
      {"mems", 0.3, 0.3, 5000.0, 0.5},
  };
  return grades;
}

const ImuGradePreset* FindImuGrade(const std::string& name) {
  for (const ImuGradePreset& g : ImuGrades())
    if (name == g.name) return &g;
  return nullptr;
}

std::string FlightModel::SourceOf(const std::string& key) const {
  for (const ModelEntry& e : entries)
    if (e.key == key) return e.source;
  return "";
}

}  // namespace driftlab
