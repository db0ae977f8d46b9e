#include "io/plots.hpp"

#include <gnuplot-iostream.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <tuple>

#include "sph/kernels.hpp"
#include "waves/dispersion.hpp"
#include "waves/wavemaker.hpp"

namespace io {
namespace {

const char* const extensions[] = {"png", "pdf"};

}  // namespace

std::string figure_output(const std::string& stem, const std::string& ext, int w, int h) {
  std::ostringstream o;
  if (ext == "png") o << "set terminal pngcairo size " << w << "," << h << " font 'Sans,11'\n";
  else o << "set terminal pdfcairo size " << w / 150.0 << "in," << h / 150.0 << "in font 'Sans,10'\n";
  o << "set output '" << stem << "." << ext << "'\n";
  return o.str();
}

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
  for (const char* ext : extensions) {
    Gnuplot gp;
    gp << figure_output(dir + "/gauges", ext, 1400, 900);
    gp << "set multiplot layout " << std::max<std::size_t>(1, eta.size()) << ",1 title '"
       << spec.name << ": free-surface elevation at the gauges'\n";
    gp << "set grid\nset key top left\nset ylabel 'eta [m]'\n";
    for (std::size_t g = 0; g < eta.size(); ++g) {
      const auto& gs = spec.gauges[g];
      std::vector<std::pair<double, double>> sph, lin;
      for (std::size_t k = 0; k < t.size(); ++k) {
        sph.emplace_back(t[k], eta[g][k]);
        if (theory) lin.emplace_back(t[k], linear_theory_elevation(spec, gs.x_m, t[k]));
      }
      std::ostringstream title;
      title.precision(4);
      title << "gauge " << gs.name << " at x = " << gs.x_m << " m";
      gp << "set title '" << title.str() << "'\n";
      if (g + 1 == eta.size()) gp << "set xlabel 't [s]'\n";
      std::vector<std::pair<double, double>> other;
      if (beside)
        for (std::size_t k = 0; k < beside->t.size(); ++k) other.emplace_back(beside->t[k], beside->eta[g][k]);
      gp << "plot '-' with lines lw 1.5 lc rgb '#1f5fbf' title '" << label << "'";
      if (beside) gp << ", '-' with lines lw 1.2 lc rgb '#808080' title '" << beside->label << "'";
      if (theory) gp << ", '-' with lines lw 1.2 dt 2 lc rgb '#d04010' title 'linear theory, Biesel height'";
      gp << "\n";
      gp.send1d(sph);
      if (beside) gp.send1d(other);
      if (theory) gp.send1d(lin);
    }
    gp << "unset multiplot\nset output\n";
  }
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
  std::vector<std::tuple<double, double, double>> pts;
  std::vector<std::tuple<double, double, double, double>> arrows;
  std::vector<std::pair<double, double>> wall;
  double vmax = 1e-12;  // over the particles in view
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.x[i] >= x0 && f.x[i] <= x1) vmax = std::max(vmax, std::hypot(f.vx[i], f.vy[i]));
  const double scale = 2.0 * spec.spacing_m / vmax;  // the fastest particle's arrow is 2 dx long
  std::size_t in_view = 0;
  for (std::size_t i = 0; i < f.size(); ++i) in_view += (f.x[i] >= x0 && f.x[i] <= x1);
  const std::size_t stride = std::max<std::size_t>(1, in_view / 600);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.x[i] < x0 || f.x[i] > x1) continue;
    pts.emplace_back(f.x[i], f.y[i], std::hypot(f.vx[i], f.vy[i]));
    if (f.id[i] % stride == 0) arrows.emplace_back(f.x[i], f.y[i], scale * f.vx[i], scale * f.vy[i]);
  }
  for (std::size_t k = 0; k < w.size(); ++k)
    if (w.x[k] >= x0 && w.x[k] <= x1 && w.y[k] <= spec.depth_m * 1.3) wall.emplace_back(w.x[k], w.y[k]);
  // Three stacked panels at true aspect ratio, so arrows point the way the water moves.
  const int panels = (x1 - x0) > 6.0 * spec.depth_m ? 3 : 1;
  const double span = (x1 - x0) / panels;
  for (const char* ext : extensions) {
    Gnuplot gp;
    gp << figure_output(dir + "/" + name, ext, 1400, 1050);
    std::ostringstream title;
    title.precision(4);
    title << spec.name << " at t = " << fl.solver().time() << " s: particles coloured by speed, velocity vectors (longest = "
          << vmax << " m/s)";
    gp << "set multiplot layout " << panels << ",1 title '" << title.str() << "'\n";
    gp << "set ylabel 'y [m]'\nset cblabel '|v| [m/s]'\nset cbrange [0:" << vmax << "]\n";
    gp << "set palette defined (0 '#30123b', 0.25 '#4686fb', 0.5 '#1be5b5', 0.75 '#f9ba38', 1 '#7a0403')\n";
    gp << "set yrange [" << -2 * spec.spacing_m << ":" << spec.depth_m * 1.3 << "]\nset size ratio -1\n";
    for (int k = 0; k < panels; ++k) {
      const double a0 = x0 + k * span, a1 = a0 + span;
      if (k + 1 == panels) gp << "set xlabel 'x [m]'\n";
      gp << "set xrange [" << a0 << ":" << a1 << "]\n";
      gp << "plot '-' with points pt 7 ps 0.4 lc palette notitle, "
            "'-' with vectors head size 0.02,20 filled lw 0.7 lc rgb '#202020' notitle, "
            "'-' with points pt 7 ps 0.35 lc rgb '#808080' " << (k == 0 ? "title 'wall particles'" : "notitle") << "\n";
      gp.send1d(pts);
      gp.send1d(arrows);
      gp.send1d(wall);
    }
    gp << "unset multiplot\nset output\n";
  }
}

void plot_obstacle_curves(const std::string& dir, const std::vector<std::string>& labels,
                          const std::vector<std::vector<std::tuple<double, double, double>>>& series) {
  const char* colours[] = {"#1f5fbf", "#d04010", "#2a9d40", "#8a3fb0", "#a07010"};
  for (const char* ext : extensions) {
    Gnuplot gp;
    gp << figure_output(dir + "/obstacle_curves", ext, 1400, 900);
    gp << "set multiplot layout 2,1 title 'Submerged impermeable rectangle, linear theory (Mei \\& Black 1969 matching)'\n";
    gp << "set grid\nset xrange [0:3]\n";
    for (int panel = 0; panel < 2; ++panel) {
      gp << "set ylabel '" << (panel == 0 ? "K_r" : "K_t") << "'\n";
      gp << (panel == 0 ? "set yrange [0:1]\nset key top right\n" : "set yrange [0.8:1.005]\nset key bottom right\n");
      if (panel == 1) gp << "set xlabel 'kh (incident wave)'\n";
      gp << "plot ";
      for (std::size_t k = 0; k < series.size(); ++k)
        gp << (k ? ", " : "") << "'-' using 1:" << (panel == 0 ? 2 : 3) << " with lines lw 2 lc rgb '"
           << colours[k % 5] << "' title '" << labels[k] << "'";
      gp << "\n";
      for (const auto& s : series) gp.send1d(s);
    }
    gp << "unset multiplot\nset output\n";
  }
}

void plot_kernels(const std::string& dir) {
  const sph::CubicSpline cubic(1.0);
  const sph::Gaussian gauss(1.0);
  const sph::WendlandC2 wendland(1.0);
  std::vector<std::tuple<double, double, double, double, double, double, double>> rows;  // q, W x3, dW/dq x3
  for (int k = 0; k <= 600; ++k) {
    const double q = 3.0 * k / 600.0, qg = std::max(q, 1e-9);  // dW/dq = r (dW/dr)/r
    const auto w = [&](const auto& K) { return q < K.support() ? K.W(q) : 0.0; };
    const auto dw = [&](const auto& K) { return q < K.support() ? K.grad_over_r(qg) * qg : 0.0; };
    rows.emplace_back(q, w(cubic), w(gauss), w(wendland), dw(cubic), dw(gauss), dw(wendland));
  }
  for (const char* ext : extensions) {
    Gnuplot gp;
    gp << figure_output(dir + "/kernels", ext, 1400, 620);
    gp << "set multiplot layout 1,2 title 'Smoothing kernels in 2-D (h = 1): the cubic spline (the thesis), the Gaussian "
          "(truncated at 3h), Wendland C2 (the modern preset)'\n";
    gp << "set grid\nset xrange [0:3]\nset xlabel 'q = r / h'\nset key top right\n";
    const char* names[] = {"cubic spline, support 2h", "Gaussian, support 3h", "Wendland C2, support 2h"};
    const char* colours[] = {"#1f5fbf", "#d04010", "#2a9d40"};
    for (int panel = 0; panel < 2; ++panel) {
      gp << "set ylabel '" << (panel == 0 ? "W h^2" : "dW/dq h^2") << "'\nset title '" << (panel == 0 ? "W(q)" : "dW/dq") << "'\n";
      gp << "plot ";
      for (int k = 0; k < 3; ++k)
        gp << (k ? ", " : "") << "'-' using 1:" << 2 + k + 3 * panel << " with lines lw 2 lc rgb '" << colours[k] << "' title '"
           << names[k] << "'";
      gp << "\n";
      for (int k = 0; k < 3; ++k) gp.send1d(rows);
    }
    gp << "unset multiplot\nset output\n";
  }
}

void plot_support(const std::string& dir, const std::string& lattice_name, const std::vector<SupportPanel>& panels) {
  for (const char* ext : extensions) {
    Gnuplot gp;
    gp << figure_output(dir + "/support", ext, 1500, 560);
    gp << "set multiplot layout 1," << panels.size() << " title 'Kernel support 2h of the cubic spline on the " << lattice_name
       << " lattice as built, h / dx = 0.8, 1.0, 1.2: neighbours counted'\n";
    gp << "set size ratio -1\nset xrange [-3.6:3.6]\nset yrange [-3.6:3.6]\nset xlabel '(x - x_i) / dx'\n"
          "set ylabel '(y - y_i) / dx'\nunset key\nset xtics 1\nset ytics 1\n";
    for (const SupportPanel& p : panels) {
      std::vector<std::pair<double, double>> in, out;
      for (const auto& [x, y] : p.lattice) {
        if (x == 0 && y == 0) continue;
        (std::hypot(x, y) < p.support_over_dx * (1 - 1e-9) ? in : out).emplace_back(x, y);
      }
      std::ostringstream t;
      t.precision(3);
      t << "h = " << p.h_over_dx << " dx: " << p.neighbours << " neighbours";
      gp << "set title '" << t.str() << "'\n";
      gp << "set object 1 circle at 0,0 size " << p.support_over_dx << " fs empty border lc rgb '#d04010' lw 2 front\n";
      gp << "plot '-' with points pt 7 ps 1.1 lc rgb '#1f5fbf', '-' with points pt 6 ps 1.1 lc rgb '#909090', "
            "'-' with points pt 7 ps 1.6 lc rgb '#d04010'\n";
      gp.send1d(in.empty() ? std::vector<std::pair<double, double>>{{99, 99}} : in);
      gp.send1d(out.empty() ? std::vector<std::pair<double, double>>{{99, 99}} : out);
      gp.send1d(std::vector<std::pair<double, double>>{{0.0, 0.0}});
      gp << "unset object 1\n";
    }
    gp << "unset multiplot\nset output\n";
  }
}

}  // namespace io
