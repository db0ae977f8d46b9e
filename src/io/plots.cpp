#include "io/plots.hpp"

#include "io/figure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <tuple>

#include "sph/kernels.hpp"
#include "waves/dispersion.hpp"
#include "waves/wavemaker.hpp"

namespace io {

double linear_theory_elevation(const flume::FlumeSpec& spec, double x, double t) {
  const auto& wm = spec.wavemaker;
  if (wm.type != flume::WavemakerSpec::Type::Piston || !wm.trajectory_csv.empty() || wm.period_s <= 0) return 0.0;
  const auto w = waves::dispersion(spec.depth_m, wm.period_s, spec.g_mps2());
  const double H = wm.stroke_m * waves::piston_height_over_stroke(w.kh);
  const double tau = t - x / w.group_celerity_mps;  // time since the wave front passed
  if (tau <= 0) return 0.0;
  const double ramp_s = wm.ramp_periods * wm.period_s;
  const double ramp = (ramp_s > 0 && tau < ramp_s) ? 0.5 * (1.0 - std::cos(std::numbers::pi * tau / ramp_s)) : 1.0;
  return 0.5 * H * ramp * std::cos(w.k * x - w.omega * t);
}

void plot_gauges(const std::string& dir, const flume::FlumeSpec& spec, const std::vector<double>& t,
                 const std::vector<std::vector<double>>& eta, const std::string& label, const GaugeSeries* beside) {
  // The flat-bed linear wave is a fair comparison only in a flat flume without obstacles.
  const bool theory = spec.wavemaker.type == flume::WavemakerSpec::Type::Piston && spec.wavemaker.trajectory_csv.empty() &&
                      spec.bed.empty() && spec.obstacles.empty();
  Figure fig{"gauges", 1400, 900, spec.name + ": free-surface elevation at the gauges", {"set key top left"}};
  for (std::size_t g = 0; g < eta.size(); ++g) {
    const auto& gs = spec.gauges[g];
    std::ostringstream title;
    title.precision(4);
    title << "gauge " << gs.name << " at x = " << gs.x_m << " m";
    Panel p{title.str(), g + 1 == eta.size() ? "t [s]" : "", "eta [m]"};
    Series sph{label, "lines lw 1.5 lc rgb '#1f5fbf'"}, other{beside ? beside->label : "", "lines lw 1.2 lc rgb '#808080'"},
        lin{"linear theory, Biesel height", "lines lw 1.2 dt 2 lc rgb '#d04010'"};
    for (std::size_t k = 0; k < t.size(); ++k) {
      sph.add(t[k], eta[g][k]);
      if (theory) lin.add(t[k], linear_theory_elevation(spec, gs.x_m, t[k]));
    }
    p.series.push_back(sph);
    if (beside) {
      for (std::size_t k = 0; k < beside->t.size(); ++k) other.add(beside->t[k], beside->eta[g][k]);
      p.series.push_back(other);
    }
    if (theory) p.series.push_back(lin);
    fig.panels.push_back(p);
  }
  if (fig.panels.empty()) fig.panels.push_back({fig.title});
  draw(dir, fig);
}

void plot_snapshot(const std::string& dir, const flume::Flume& fl, const std::string& name, double x_max_m,
                   double x_min_m) {
  const auto& f = fl.solver().fluid();
  const auto& w = fl.solver().walls();
  const auto& spec = fl.spec();
  double x1 = spec.length_m + spec.spacing_m;
  if (spec.wavemaker.period_s > 0) {
    const auto lw = waves::dispersion(spec.depth_m, spec.wavemaker.period_s, spec.g_mps2());
    x1 = std::min(x1, 2.5 * lw.wavelength_m);
  }
  if (x_max_m > 0) x1 = x_max_m;
  const double x0 = std::isfinite(x_min_m) ? x_min_m : -spec.spacing_m - 0.5 * spec.wavemaker.stroke_m;
  double vmax = 1e-12;  // over the particles in view
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.x[i] >= x0 && f.x[i] <= x1) vmax = std::max(vmax, std::hypot(f.vx[i], f.vy[i]));
  const double scale = 2.0 * spec.spacing_m / vmax;  // the fastest particle's arrow is 2 dx long
  std::size_t in_view = 0;
  for (std::size_t i = 0; i < f.size(); ++i) in_view += (f.x[i] >= x0 && f.x[i] <= x1);
  const std::size_t stride = std::max<std::size_t>(1, in_view / 600);
  Series pts{"", "points pt 7 ps 0.4 lc palette"}, arrows{"", "vectors head size 0.02,20 filled lw 0.7 lc rgb '#202020'"},
      wall{"wall particles", "points pt 7 ps 0.35 lc rgb '#808080'"};
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.x[i] < x0 || f.x[i] > x1) continue;
    pts.add(f.x[i], f.y[i], std::hypot(f.vx[i], f.vy[i]));
    if (f.id[i] % stride == 0) arrows.rows.push_back({f.x[i], f.y[i], scale * f.vx[i], scale * f.vy[i]});
  }
  pts.using_columns = "1:2:3";
  arrows.using_columns = "1:2:3:4";
  for (std::size_t k = 0; k < w.size(); ++k)
    if (w.x[k] >= x0 && w.x[k] <= x1 && w.y[k] <= spec.depth_m * 1.3) wall.add(w.x[k], w.y[k]);
  // Three stacked panels at true aspect ratio, so arrows point the way the water moves.
  const int panels = (x1 - x0) > 6.0 * spec.depth_m ? 3 : 1;
  const double span = (x1 - x0) / panels;
  std::ostringstream title, range;
  title.precision(4);
  title << spec.name << " at t = " << fl.solver().time() << " s: particles coloured by speed, velocity vectors (longest = "
        << vmax << " m/s)";
  range << "set yrange [" << -2 * spec.spacing_m << ":" << spec.depth_m * 1.3 << "]";
  Figure fig{name, 1400, 1050, title.str(),
             {"set cblabel '|v| [m/s]'", "set cbrange [0:" + std::to_string(vmax) + "]",
              "set palette defined (0 '#30123b', 0.25 '#4686fb', 0.5 '#1be5b5', 0.75 '#f9ba38', 1 '#7a0403')", range.str(),
              "set size ratio -1"}};
  for (int k = 0; k < panels; ++k) {
    const double a0 = x0 + k * span, a1 = a0 + span;
    std::ostringstream xr;
    xr << "set xrange [" << a0 << ":" << a1 << "]";
    Series wall_k = wall;
    if (k > 0) wall_k.title.clear();
    fig.panels.push_back({"", k + 1 == panels ? "x [m]" : "", "y [m]", {xr.str()}, {}, {pts, arrows, wall_k}});
  }
  // One panel: its title is the figure's.
  draw(dir, fig);
}

void plot_obstacle_curves(const std::string& dir, const std::vector<std::string>& labels,
                          const std::vector<std::vector<std::tuple<double, double, double>>>& series) {
  Figure fig{"obstacle_curves", 1400, 900, "Submerged impermeable rectangle, linear theory (Mei \\& Black 1969 matching)",
             {"set xrange [0:3]"}};
  for (int panel = 0; panel < 2; ++panel) {
    Panel p{"", panel == 1 ? "kh (incident wave)" : "", panel == 0 ? "K_r" : "K_t",
            {panel == 0 ? "set yrange [0:1]" : "set yrange [0.8:1.005]", panel == 0 ? "set key top right" : "set key bottom right"}};
    for (std::size_t k = 0; k < series.size(); ++k) {
      Series s{labels[k], "lines lw 2"};
      for (const auto& [kh, kr, kt] : series[k]) s.add(kh, panel == 0 ? kr : kt);
      p.series.push_back(s);
    }
    fig.panels.push_back(p);
  }
  draw(dir, fig);
}

void plot_kernels(const std::string& dir) {
  const sph::CubicSpline cubic(1.0);
  const sph::Gaussian gauss(1.0);
  const sph::WendlandC2 wendland(1.0);
  const char* names[] = {"cubic spline, support 2h", "Gaussian, support 3h", "Wendland C2, support 2h"};
  Figure fig{"kernels", 1400, 620,
             "Smoothing kernels in 2-D (h = 1): the cubic spline (the thesis), the Gaussian (truncated at 3h), Wendland C2 "
             "(the modern preset)",
             {"set xrange [0:3]"}};
  fig.columns = 2;
  for (int panel = 0; panel < 2; ++panel) {
    Panel p{panel == 0 ? "W(q)" : "dW/dq", "q = r / h", panel == 0 ? "W h^2" : "dW/dq h^2"};
    for (int k = 0; k < 3; ++k) p.series.push_back({names[k], "lines lw 2"});
    for (int i = 0; i <= 600; ++i) {
      const double q = 3.0 * i / 600.0, qg = std::max(q, 1e-9);  // dW/dq = r (dW/dr)/r
      const auto value = [&](const auto& K) {
        if (q >= K.support()) return 0.0;
        return panel == 0 ? K.W(q) : K.grad_over_r(qg) * qg;
      };
      p.series[0].add(q, value(cubic));
      p.series[1].add(q, value(gauss));
      p.series[2].add(q, value(wendland));
    }
    fig.panels.push_back(p);
  }
  draw(dir, fig);
}

void plot_support(const std::string& dir, const std::string& lattice_name, const std::vector<SupportPanel>& panels) {
  Figure fig{"support", 1500, 560,
             "Kernel support 2h of the cubic spline on the " + lattice_name +
                 " lattice as built, h / dx = 0.8, 1.0, 1.2: neighbours counted",
             {"set size ratio -1", "set xrange [-3.6:3.6]", "set yrange [-3.6:3.6]", "unset key", "set xtics 1", "set ytics 1"}};
  fig.columns = static_cast<int>(std::max<std::size_t>(1, panels.size()));
  for (const SupportPanel& sp : panels) {
    Series in{"", "points pt 7 ps 1.1 lc rgb '#1f5fbf'"}, out{"", "points pt 6 ps 1.1 lc rgb '#909090'"},
        centre{"", "points pt 7 ps 1.6 lc rgb '#d04010'"};
    for (const auto& [x, y] : sp.lattice) {
      if (x == 0 && y == 0) continue;
      (std::hypot(x, y) < sp.support_over_dx * (1 - 1e-9) ? in : out).add(x, y);
    }
    centre.add(0.0, 0.0);
    std::ostringstream t, circle;
    t.precision(3);
    t << "h = " << sp.h_over_dx << " dx: " << sp.neighbours << " neighbours";
    circle << "set object 1 circle at 0,0 size " << sp.support_over_dx << " fs empty border lc rgb '#d04010' lw 2 front";
    fig.panels.push_back({t.str(), "(x - x_i) / dx", "(y - y_i) / dx", {circle.str()}, {}, {in, out, centre}});
  }
  draw(dir, fig);
}

}  // namespace io
