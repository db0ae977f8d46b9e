// The figures of a run and of the theory commands, declared on the plotting layer
// (io/figure.hpp); each is written as PNG (to look at) and PDF (for the report).
#pragma once
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "flume/flume.hpp"

namespace io {

// Linear-theory elevation at a gauge (Airy wave of Biesel height for the piston's stroke,
// eta = H/2 cos(k x - omega t), switched on by the paddle's ramp delayed by x / c_g).
double linear_theory_elevation(const flume::FlumeSpec& spec, double x_m, double t_s);

// Another run's gauge records drawn beside a run's own (sphflume run --beside DIR).
struct GaugeSeries {
  std::string label;
  std::vector<double> t;
  std::vector<std::vector<double>> eta;  // per gauge, in the run's gauge order
};

// gauges.png/.pdf: elevation at every gauge against time, with the linear-theory wave; `label`
// names this run's line, and `beside` (optional) another run's.
void plot_gauges(const std::string& dir, const flume::FlumeSpec& spec, const std::vector<double>& t,
                 const std::vector<std::vector<double>>& eta, const std::string& label = "SPH",
                 const GaugeSeries* beside = nullptr);
// <dir>/<name>.png/.pdf: particles coloured by speed with velocity vectors, at the current time,
// from x_min_m (NaN: the paddle) to x_max_m (0: 2.5 wavelengths or the tank's end).
void plot_snapshot(const std::string& dir, const flume::Flume& flume, const std::string& name = "snapshot",
                   double x_max_m = 0, double x_min_m = std::numeric_limits<double>::quiet_NaN());

// obstacle_curves.png/.pdf: Kr and Kt of submerged rectangles against kh. series[s] holds
// (kh, Kr, Kt) rows for the label labels[s].
void plot_obstacle_curves(const std::string& dir, const std::vector<std::string>& labels,
                          const std::vector<std::vector<std::tuple<double, double, double>>>& series);

// kernels.png/.pdf: W and dW/dq against q = r/h (h = 1) for the cubic spline, the Gaussian and
// Wendland C2 in 2-D (thesis Figs. 1-2).
void plot_kernels(const std::string& dir);

// One h/dx of the support figure: the lattice points of the built flume around an interior
// particle (relative positions in units of dx), the support radius in dx and the neighbours counted.
struct SupportPanel {
  double h_over_dx = 0, support_over_dx = 0;
  int neighbours = 0;
  std::vector<std::pair<double, double>> lattice;  // (x - x_i, y - y_i) / dx
};
// support.png/.pdf: the kernel support drawn on the lattice for each panel (thesis Fig. 3).
void plot_support(const std::string& dir, const std::string& lattice_name, const std::vector<SupportPanel>& panels);

}  // namespace io
