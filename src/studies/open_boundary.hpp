// The open-boundary studies' building blocks (open_boundary.cpp), shared with their CI short
// form (tests/regression/test_open_boundary_short.cpp).
#pragma once
#include <string>
#include <vector>

#include "studies/study.hpp"

namespace studies {

// One absorber configuration at the far end of studies/open-boundary/base.toml.
struct Absorber {
  std::string label, type;  // type: none, vertical_plates, horizontal_plates, lattice, sponge
  int spacing = 3;          // structure line spacing in particle spacings
  double length_L = 1.0;    // zone length in wavelengths
};

// The --set overrides that put this absorber in the base scene (tank length, absorber keys).
std::vector<std::string> absorber_sets(const Absorber& a, double wavelength_m);

// What a run says of its absorber: Kr as measured and corrected for the scheme's decay, the
// decay itself, the steadiness of the wave height, the separation window.
struct AbsorberOutcome {
  bool ok = false;
  std::string why;  // when not ok
  double Kr = 0, Kr_corrected = 0, decay_per_L = 0, steadiness = 0;
  double t_from = 0, t_to = 0;
  std::vector<double> period_mid, period_height;  // height per period at the first separation gauge
};
AbsorberOutcome analyse_absorber(const CaseResult& r);

}  // namespace studies
