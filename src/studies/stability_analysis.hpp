// The stability suite's comparisons as library functions, each tested on a record whose answer
// is known (tests/unit/test_stability_analysis.cpp): the energy audit, the dam-break front
// against Martin & Moyce (1952) and Koshizuka & Oka (1996), the impact pressure against the
// band of Lobovsky et al. (2014).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace studies {

using Series = std::vector<std::pair<double, double>>;  // (x, y) points of a measurement

// Linear interpolation of (t, y) at x; NaN outside [t.front(), t.back()].
double interpolate(const std::vector<double>& t, const std::vector<double>& y, double x);
// Whitespace-separated pairs, one a line (reference_data/dambreak/*.txt).
Series read_pairs(const std::string& path);

// Energy audit: the largest E(t_i) - E(t_0) - W(t_i), the energy gained beyond the work W that
// moving walls did on the water (viscosity, sponges and impacts only take energy) [J/m].
double energy_gained_beyond_work(const std::vector<double>& energy, const std::vector<double>& work);
// The largest rise of E above the lowest E seen since t_from (after a paddle stops, energy may
// only fall) [J/m].
double energy_rise_after(const std::vector<double>& t, const std::vector<double>& energy, double t_from);

// The dam-break surge front Z(T) = x_front / a against T = t sqrt(2 g / a), up to the impact
// (measured points with Z < z_impact).
struct FrontComparison {
  double worst = 0, worst_T = 0;      // max |Z/Z_MM - 1| over both Martin & Moyce series, and where
  double worst_ko = 0;                // the same against Koshizuka & Oka
  double best_T0 = 0, best_shifted = 0;  // the release delay T0 in [0, 0.6] that fits Martin & Moyce best, and its worst
  std::string points;                 // " T = ..: z vs Z;" for every Martin & Moyce point compared
};
FrontComparison compare_front(const std::vector<double>& T, const std::vector<double>& Z, const Series& mm_a,
                              const Series& mm_b, const Series& ko, double z_impact = 3.9);

// The impact pressure's peak against the band of the measured peaks.
struct PeakComparison {
  double peak = 0, peak_at = 0;  // the largest p/(rho g H) and its t/T
  bool inside = false;           // within [band_lo, band_hi]
  double miss = 0;               // how far outside the band (0 inside)
};
PeakComparison compare_peak(const std::vector<double>& t, const std::vector<double>& p, double band_lo, double band_hi);
// The first t at which p exceeds level (NaN if never).
double first_above(const std::vector<double>& t, const std::vector<double>& p, double level);

}  // namespace studies
