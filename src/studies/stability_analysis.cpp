#include "studies/stability_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace studies {

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double x) {
  if (t.empty() || x < t.front() || x > t.back()) return NAN;
  const auto it = std::lower_bound(t.begin(), t.end(), x);
  if (it == t.begin()) return y.front();
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  const double s = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + s * (y[k] - y[k - 1]);
}

Series read_pairs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Series out;
  double a, b;
  while (in >> a >> b) out.emplace_back(a, b);
  return out;
}

double energy_gained_beyond_work(const std::vector<double>& energy, const std::vector<double>& work) {
  double excess = 0;
  for (std::size_t i = 0; i < energy.size() && i < work.size(); ++i)
    excess = std::max(excess, energy[i] - energy.front() - work[i]);
  return excess;
}

double energy_rise_after(const std::vector<double>& t, const std::vector<double>& energy, double t_from) {
  double low = 1e300, rise = 0;
  for (std::size_t i = 0; i < energy.size(); ++i) {
    if (t[i] < t_from) continue;
    low = std::min(low, energy[i]);
    rise = std::max(rise, energy[i] - low);
  }
  return rise;
}

FrontComparison compare_front(const std::vector<double>& T, const std::vector<double>& Z, const Series& mm_a,
                              const Series& mm_b, const Series& ko, double z_impact) {
  FrontComparison c;
  std::ostringstream pts;
  pts.precision(3);
  for (const Series* series : {&mm_a, &mm_b})
    for (const auto& [Tm, Zm] : *series) {
      if (Zm >= z_impact) continue;
      const double z = interpolate(T, Z, Tm);
      const double e = std::abs(z / Zm - 1.0);
      if (e > c.worst) { c.worst = e; c.worst_T = Tm; }
      pts << " T = " << Tm << ": " << z << " vs " << Zm << ";";
    }
  for (const auto& [Tk, Zk] : ko)
    if (Zk < z_impact && Tk > 0) c.worst_ko = std::max(c.worst_ko, std::abs(interpolate(T, Z, Tk) / Zk - 1.0));
  // The experiments released their columns by bursting a diaphragm or lifting a gate, which
  // takes a moment: the same comparison with the SPH front delayed by the T0 that fits best.
  c.best_shifted = 1e9;
  for (double T0 = 0; T0 <= 0.6 + 1e-9; T0 += 0.005) {
    double w = 0;
    for (const Series* series : {&mm_a, &mm_b})
      for (const auto& [Tm, Zm] : *series)
        if (Zm < z_impact) w = std::max(w, std::abs(interpolate(T, Z, Tm - T0) / Zm - 1.0));
    if (w < c.best_shifted) { c.best_shifted = w; c.best_T0 = T0; }
  }
  c.points = pts.str();
  return c;
}

PeakComparison compare_peak(const std::vector<double>& t, const std::vector<double>& p, double band_lo, double band_hi) {
  PeakComparison c;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] > c.peak) { c.peak = p[i]; c.peak_at = t[i]; }
  c.inside = c.peak >= band_lo && c.peak <= band_hi;
  c.miss = c.inside ? 0.0 : (c.peak < band_lo ? band_lo - c.peak : c.peak - band_hi);
  return c;
}

double first_above(const std::vector<double>& t, const std::vector<double>& p, double level) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] > level) return t[i];
  return NAN;
}

}  // namespace studies
