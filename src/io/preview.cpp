#include "io/preview.hpp"

#include <gnuplot-iostream.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "io/figure.hpp"
#include "sph/kernels.hpp"
#include "waves/dispersion.hpp"

namespace io {
namespace {

using flume::Point;

std::string fmt(double v, int precision = 3) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

// gnuplot's "polygon from a to b to ... to a".
std::string polygon(const std::vector<Point>& p) {
  std::ostringstream o;
  o.precision(10);
  o << "polygon from " << p[0].x << "," << p[0].y;
  for (std::size_t k = 1; k < p.size(); ++k) o << " to " << p[k].x << "," << p[k].y;
  o << " to " << p[0].x << "," << p[0].y;
  return o.str();
}

// The bed surface sampled at its vertices between x0 and x1, from x0 to x1.
std::vector<Point> bed_between(const flume::Flume& fl, double x0, double x1) {
  std::vector<Point> line{{x0, fl.bed_y(x0)}};
  for (const Point& p : fl.spec().bed)
    if (p.x > x0 && p.x < x1) line.push_back(p);
  line.push_back({x1, fl.bed_y(x1)});
  return line;
}

struct Window { double x0, x1, y0, y1; };

// Particles of the built flume inside a window, by kind: fluid, fixed wall, paddle.
struct Dots { std::vector<std::pair<double, double>> fluid, fixed, paddle; };
Dots dots_in(const flume::Flume& fl, const Window& w) {
  Dots d;
  const auto& f = fl.solver().fluid();
  const auto& s = fl.solver().walls();
  const auto in = [&](double x, double y) { return x >= w.x0 && x <= w.x1 && y >= w.y0 && y <= w.y1; };
  for (std::size_t i = 0; i < f.size(); ++i)
    if (in(f.x[i], f.y[i])) d.fluid.emplace_back(f.x[i], f.y[i]);
  for (std::size_t k = 0; k < s.size(); ++k)
    if (in(s.x[k], s.y[k])) (s.body[k] == 1 ? d.paddle : d.fixed).emplace_back(s.x[k], s.y[k]);
  return d;
}

}  // namespace

NearestParticle nearest_fluid_particle(const flume::Flume& fl, double x, double y) {
  const auto& f = fl.solver().fluid();
  const auto& walls = fl.solver().walls();
  NearestParticle p;
  if (f.size() == 0) return p;
  std::size_t best = 0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (std::hypot(f.x[i] - x, f.y[i] - y) < std::hypot(f.x[best] - x, f.y[best] - y)) best = i;
  p.found = true;
  p.x = f.x[best];
  p.y = f.y[best];
  // Lattice points exactly at the support's edge (W = 0 there) are not neighbours, whatever the rounding.
  const double support = sph::kernel_support_ratio(fl.spec().kernel) * fl.smoothing_length() * (1 - 1e-9);
  for (std::size_t i = 0; i < f.size(); ++i) p.neighbours += i != best && std::hypot(f.x[i] - p.x, f.y[i] - p.y) < support;
  for (std::size_t k = 0; k < walls.size(); ++k) p.neighbours += std::hypot(walls.x[k] - p.x, walls.y[k] - p.y) < support;
  return p;
}

PreviewFacts draw_preview(const flume::Flume& fl, const std::string& file) {
  namespace fs = std::filesystem;
  const std::string ext = fs::path(file).extension().string();
  if (ext != ".png" && ext != ".pdf")
    throw std::invalid_argument("--out " + file + ": the preview is drawn as .png or .pdf");
  const std::string stem = (fs::path(file).parent_path() / fs::path(file).stem()).string();
  if (!fs::path(file).parent_path().empty()) fs::create_directories(fs::path(file).parent_path());

  const flume::FlumeSpec& spec = fl.spec();
  const double dx = spec.spacing_m, h = fl.smoothing_length(), L = spec.length_m, top = spec.wall_height_m;
  const double support = sph::kernel_support_ratio(spec.kernel) * h;
  PreviewFacts facts;

  // The paddle face's range over the run (any signal: sampled at 4,000 instants).
  if (spec.wavemaker.type == flume::WavemakerSpec::Type::Piston)
    for (int k = 0; k <= 4000; ++k) {
      const double x = fl.paddle_x(spec.duration_s * k / 4000.0) - fl.paddle_x(0);
      facts.stroke_min_m = std::min(facts.stroke_min_m, x);
      facts.stroke_max_m = std::max(facts.stroke_max_m, x);
    }
  if (spec.wavemaker.type == flume::WavemakerSpec::Type::Piston && spec.wavemaker.period_s > 0 &&
      spec.wavemaker.signal == flume::WavemakerSpec::Signal::Regular)
    facts.wavelength_m = waves::dispersion(spec.depth_m, spec.wavemaker.period_s, spec.g_mps2()).wavelength_m;

  // Neighbours of the fluid particle nearest mid-depth in the middle of the water.
  const double cx0 = spec.column_m ? spec.column_m->first : 0.0, cx1 = spec.column_m ? spec.column_m->second : L;
  const double mid = 0.5 * (cx0 + cx1);
  facts.neighbours = nearest_fluid_particle(fl, mid, fl.bed_y(mid) + 0.5 * spec.depth_m).neighbours;

  // Gnuplot objects (drawn in every panel): bed, water, stroke range, absorber, obstacles.
  const double x_lo = std::min(facts.stroke_min_m, 0.0) - (fl.wall_layers() + 1) * dx;
  const double x_hi = L + (fl.wall_layers() + 1) * dx;
  double bed_min = 0;
  for (double x = x_lo; x <= x_hi; x += 0.01 * (x_hi - x_lo)) bed_min = std::min(bed_min, fl.bed_y(x));
  for (const Point& p : spec.bed) bed_min = std::min(bed_min, p.y);
  const double y_floor = bed_min - std::max(0.1 * std::min(top, x_hi - x_lo), (fl.wall_layers() + 3) * dx);
  std::ostringstream obj;
  obj.precision(10);
  int id = 1;
  {
    std::vector<Point> ground = bed_between(fl, x_lo, x_hi);
    ground.push_back({x_hi, y_floor});
    ground.push_back({x_lo, y_floor});
    obj << "set object " << id++ << " " << polygon(ground) << " fs solid 1 noborder fc rgb '#c9b48a' back\n";
    std::vector<Point> water = bed_between(fl, cx0, cx1);
    std::reverse(water.begin(), water.end());
    water.insert(water.begin(), {{cx0, spec.depth_m}, {cx1, spec.depth_m}});
    obj << "set object " << id++ << " " << polygon(water) << " fs solid 0.55 noborder fc rgb '#7fb2e5' back\n";
  }
  if (spec.wavemaker.type == flume::WavemakerSpec::Type::Piston && facts.stroke_max_m > facts.stroke_min_m)
    obj << "set object " << id++ << " rect from " << facts.stroke_min_m << "," << fl.bed_y(0) << " to " << facts.stroke_max_m
        << "," << top << " fs solid 0.45 noborder fc rgb '#f2a541' back\n";
  const auto& ab = spec.absorber;
  if (ab.type == flume::AbsorberSpec::Type::Sponge || ab.is_structure()) {
    const double a0 = ab.type == flume::AbsorberSpec::Type::Sponge ? L - ab.length_m : ab.start_m, a1 = ab.type == flume::AbsorberSpec::Type::Sponge ? L : ab.start_m + ab.length_m;
    obj << "set object " << id++ << " rect from " << a0 << "," << std::max(fl.bed_y(a0), fl.bed_y(a1)) << " to " << a1 << "," << top
        << (ab.type == flume::AbsorberSpec::Type::Sponge ? " fs pattern 4 border lc rgb '#2a9d40' fc rgb '#2a9d40' back\n"
                                : " fs empty border lc rgb '#2a9d40' dt 3 back\n");
  }
  for (const auto& o : spec.obstacles)
    obj << "set object " << id++ << " " << polygon(o.polygon) << " fs solid 1 border lc rgb '#303030' fc rgb '#8c8c8c' front\n";

  // The flume in stacked panels of at most 12 wall heights each, drawn at true aspect ratio
  // (axis margins placed in screen coordinates so one metre is as long in x as in y).
  const int width = 1600;
  const double span_total = x_hi - x_lo;
  const int panels = std::clamp(static_cast<int>(std::ceil(span_total / (12.0 * (top - y_floor)))), 1, 4);
  const double span = span_total / panels;
  // A tall tank (a dam break's) is drawn narrower, at most 900 pixels high.
  const double plot_w_px = std::min(0.88 * width, 900.0 * span / (top * 1.25 - y_floor)), px_per_m = plot_w_px / span;
  // Room above the walls for the gauges' rotated labels: the longest one at about 6 pixels a character.
  const auto gauge_label = [&](const flume::GaugeSpec& g) {
    std::string text = g.name + ": " + fmt(g.x_m, 4) + " m";
    if (facts.wavelength_m > 0) text += " = " + fmt(g.x_m / facts.wavelength_m, 3) + " L";
    return text;
  };
  std::size_t longest = 10;
  for (const auto& g : spec.gauges) longest = std::max(longest, gauge_label(g).size());
  const double label_room = (6.2 * static_cast<double>(longest) + 20.0) / px_per_m;
  const double y_top = top + label_room;
  const double panel_px = (y_top - y_floor) * px_per_m, panel_gap_px = 55, title_px = 45, inset_px = 500;
  const int height = static_cast<int>(title_px + panels * (panel_px + panel_gap_px) + inset_px);

  // Labels and arrows of the panel over [a0, a1]: the paddle, the far wall, gauges, probes, dimensions.
  const double xd = cx1 - std::min(0.04 * L, 0.25 * (cx1 - cx0));
  const double y_dim = y_floor + 0.55 * (bed_min - y_floor);
  const auto annotations = [&](double a0, double a1) {
    std::ostringstream ann;
    ann.precision(10);
    const auto in = [&](double x) { return x >= a0 && x <= a1; };
    for (const auto& g : spec.gauges) {
      if (!in(g.x_m)) continue;
      ann << "set arrow from " << g.x_m << "," << fl.bed_y(g.x_m) << " to " << g.x_m << "," << top
          << " nohead dt 2 lw 1.2 lc rgb '#d04010' front\n";
      ann << "set label '" << gauge_label(g) << "' at " << g.x_m << "," << top << " rotate by 90 left offset 0,0.3 font ',8' tc rgb '#d04010' front\n";
    }
    // Run-up gauges: their line along the slope or wall, solid, labelled at its top.
    for (const auto& r : spec.runups)
      if (in(r.from.x) || in(r.to.x)) {
        ann << "set arrow from " << r.from.x << "," << r.from.y << " to " << r.to.x << "," << r.to.y
            << " nohead lw 2.5 lc rgb '#d04010' front\n";
        ann << "set label 'run-up " << r.name << "' at " << 0.5 * (r.from.x + r.to.x) << "," << 0.5 * (r.from.y + r.to.y)
            << " right offset -0.8,0.9 font ',8' tc rgb '#d04010' front\n";
      }
    for (const auto& p : spec.probes)
      if (in(p.x_m))
        ann << "set label '" << p.name << "' at " << p.x_m << "," << p.y_m
            << " point pt 2 ps 1.2 lc rgb '#8a3fb0' offset 0.6,0.4 font ',8' tc rgb '#8a3fb0' front\n";
    // The tank's length, clipped to the panel, with heads only at its true ends.
    const double l0 = std::max(0.0, a0), l1 = std::min(L, a1);
    if (l1 > l0) {
      const char* heads = l0 == 0.0 && l1 == L ? "heads" : l0 == 0.0 ? "backhead" : l1 == L ? "head" : "nohead";
      ann << "set arrow from " << l0 << "," << y_dim << " to " << l1 << "," << y_dim << " " << heads
          << " size screen 0.006,30 lw 1 lc rgb '#202020' front\n";
      if (in(0.5 * L))
        ann << "set label 'tank length " << fmt(L, 4) << " m' at " << 0.5 * L << "," << y_dim << " center offset 0,-0.7 font ',9' front\n";
    }
    if (in(xd))
      ann << "set arrow from " << xd << "," << fl.bed_y(xd) << " to " << xd << "," << spec.depth_m
          << " heads size screen 0.006,30 lw 1 lc rgb '#1f3f8f' front\n"
          << "set label 'd = " << fmt(spec.depth_m, 3) << " m' at " << xd << "," << 0.5 * (fl.bed_y(xd) + spec.depth_m)
          << " right offset -0.5,0 font ',9' tc rgb '#1f3f8f' front\n";
    if (in(L))
      ann << "set label 'walls " << fmt(top - fl.bed_y(L), 3) << " m high' at " << L << "," << top
          << " right offset -0.5,-0.6 font ',8' front\n";
    if (spec.wavemaker.type == flume::WavemakerSpec::Type::Piston && in(0))
      ann << "set label 'paddle, stroke " << fmt(facts.stroke_max_m - facts.stroke_min_m, 3) << " m' at 0," << top
          << " left offset 0.5,-0.6 font ',8' tc rgb '#b06000' front\n";
    if (ab.type != flume::AbsorberSpec::Type::None) {
      const double a_start = ab.type == flume::AbsorberSpec::Type::Sponge ? L - ab.length_m : ab.start_m;
      if (in(a_start))
        ann << "set label '"
            << (ab.type == flume::AbsorberSpec::Type::Sponge ? std::string("sponge") : ab.type_name() + ", every " + std::to_string(ab.spacing) + " dx")
            << ", " << fmt(ab.length_m, 3) << " m' at " << a_start << "," << top
            << " left offset 0.5,-1.6 font ',8' tc rgb '#2a9d40' front\n";
    }
    return ann.str();
  };

  // The whole wall particles, for the structure and obstacle rings (small: walls are lines).
  const Dots all_walls = dots_in(fl, {x_lo, x_hi, y_floor, top + 1});

  // Insets: the paddle's corner, and the first obstacle's upstream corner or the absorber's start
  // or the far wall at the surface.
  struct Inset { std::string title; Window w; };
  std::vector<Inset> insets;
  const double zoom = std::max(10.0 * dx, 2.8 * support);  // the inset's height [m]; its width is 1.6 times that
  const double corner_y = fl.bed_y(0) - (fl.wall_layers() + 0.6) * dx;
  insets.push_back({"at the paddle (x = 0)", {x_lo - dx, x_lo - dx + 1.6 * zoom, corner_y, corner_y + zoom}});
  if (!spec.obstacles.empty()) {
    const auto& poly = spec.obstacles[0].polygon;
    Point c = poly[0];
    for (const Point& p : poly)
      if (p.y > c.y - 1e-9 && (p.y > c.y + 1e-9 || p.x < c.x)) c = p;  // highest, then leftmost vertex
    insets.push_back({"obstacle " + spec.obstacles[0].name + ", upstream crest corner",
                      {c.x - 0.8 * zoom, c.x + 0.8 * zoom, c.y - 0.5 * zoom, c.y + 0.5 * zoom}});
  } else if (ab.is_structure()) {
    insets.push_back({"absorber start (x = " + fmt(ab.start_m, 4) + " m)",
                      {ab.start_m - 0.8 * zoom, ab.start_m + 0.8 * zoom, spec.depth_m - 0.6 * zoom, spec.depth_m + 0.4 * zoom}});
  } else if (spec.column_m) {
    insets.push_back({"column front", {cx1 - 0.8 * zoom, cx1 + 0.8 * zoom, spec.depth_m - 0.6 * zoom, spec.depth_m + 0.4 * zoom}});
  } else {
    insets.push_back({"far wall at the surface", {L - 1.2 * zoom, L + 0.4 * zoom, spec.depth_m - 0.6 * zoom, spec.depth_m + 0.4 * zoom}});
  }

  Gnuplot gp;
  gp << figure_output(stem, ext.substr(1), width, height) << "set termoption noenhanced\n";
  std::ostringstream title;
  title << spec.name << " (" << (spec.source.empty() ? std::string("scene") : fs::path(spec.source).filename().string())
        << "), as built: " << fl.fluid_count() << " fluid + " << fl.wall_count() << " wall particles, dx = " << fmt(100 * dx, 3)
        << " cm, h = " << fmt(spec.smoothing_ratio, 3) << " dx, " << spec.preset << " preset";
  if (facts.wavelength_m > 0) title << ", T = " << fmt(spec.wavemaker.period_s, 3) << " s, L = " << fmt(facts.wavelength_m, 4) << " m";
  gp << "set multiplot title '" << title.str() << "' font ',12'\n";
  gp << obj.str();
  gp << "unset key\nset tics out nomirror font ',9'\nset xlabel 'x [m]' font ',9' offset 0,0.5\nset ylabel 'y [m]' font ',9'\n";
  // The solid outline: paddle face, bed, far wall.
  std::vector<std::pair<double, double>> outline{{0.0, top}, {0.0, fl.bed_y(0)}};
  for (const Point& p : spec.bed)
    if (p.x > 0 && p.x < L) outline.emplace_back(p.x, p.y);
  outline.emplace_back(L, fl.bed_y(L));
  outline.emplace_back(L, top);
  for (int k = 0; k < panels; ++k) {
    const double a0 = x_lo + k * span, a1 = a0 + span;
    const double y1 = 1.0 - (title_px + k * (panel_px + panel_gap_px)) / height, y0 = y1 - panel_px / height;
    gp << "set lmargin at screen 0.07\nset rmargin at screen " << 0.07 + plot_w_px / width << "\n"
       << "set tmargin at screen " << y1 << "\nset bmargin at screen " << y0 << "\n";
    gp << "set xrange [" << a0 << ":" << a1 << "]\nset yrange [" << y_floor << ":" << y_top << "]\n";
    gp << "unset arrow\nunset label\n" << annotations(a0, a1);
    // The solid outline and the wall particles as fine dots.
    gp << "plot '-' with lines lw 2 lc rgb '#303030', '-' with points pt 7 ps 0.12 lc rgb '#404040', "
          "'-' with points pt 7 ps 0.15 lc rgb '#b06000', '-' with lines lw 1 dt 2 lc rgb '#1f3f8f'\n";
    gp.send1d(outline);
    gp.send1d(all_walls.fixed);
    gp.send1d(all_walls.paddle.empty() ? std::vector<std::pair<double, double>>{{x_lo - 1, y_floor - 1}} : all_walls.paddle);
    gp.send1d(std::vector<std::pair<double, double>>{{cx0, spec.depth_m}, {cx1, spec.depth_m}});
  }
  // The insets: particles as laid, the kernel support of one fluid particle, the spacing.
  gp << "unset object\nunset arrow\nunset label\n";
  const double inset_top = (inset_px - 40) / height, inset_bottom = 50.0 / height;
  for (std::size_t k = 0; k < insets.size(); ++k) {
    const Window& w = insets[k].w;
    const Dots d = dots_in(fl, w);
    // Equal scales in x and y: the inset's box is as tall as its window is in metres.
    const double box_h = inset_top - inset_bottom, box_w = box_h * height / width * (w.x1 - w.x0) / (w.y1 - w.y0);
    const double left = 0.07 + 0.5 * k;
    gp << "set lmargin at screen " << left << "\nset rmargin at screen " << left + box_w << "\n"
       << "set tmargin at screen " << inset_top << "\nset bmargin at screen " << inset_bottom << "\n";
    gp << "set xrange [" << w.x0 << ":" << w.x1 << "]\nset yrange [" << w.y0 << ":" << w.y1 << "]\n";
    gp << "set title '" << insets[k].title << "' font ',10'\n";
    // The support circle around the fluid particle nearest the inset's centre-right.
    const NearestParticle c = nearest_fluid_particle(fl, w.x0 + 0.62 * (w.x1 - w.x0), w.y0 + 0.55 * (w.y1 - w.y0));
    if (c.found) {
      gp << "set object 1 circle at " << c.x << "," << c.y << " size " << support << " fs empty border lc rgb '#d04010' lw 1.5 front\n";
      gp << "set label 1 'kernel support " << fmt(sph::kernel_support_ratio(spec.kernel), 2) << "h = " << fmt(100 * support, 3)
         << " cm: " << c.neighbours << " neighbours' at " << w.x0 + 0.05 * (w.x1 - w.x0) << "," << w.y1 - 0.12 * (w.y1 - w.y0)
         << " left font ',9' tc rgb '#d04010' boxed front\n";
    }
    gp << "set arrow 1 from " << w.x0 + 0.05 * (w.x1 - w.x0) << "," << w.y1 - 0.06 * (w.y1 - w.y0) << " to "
       << w.x0 + 0.05 * (w.x1 - w.x0) + dx << "," << w.y1 - 0.06 * (w.y1 - w.y0) << " heads size screen 0.004,90 lw 1.5 front\n";
    gp << "set label 2 'dx = " << fmt(100 * dx, 3) << " cm' at " << w.x0 + 0.05 * (w.x1 - w.x0) + 1.2 * dx << ","
       << w.y1 - 0.06 * (w.y1 - w.y0) << " left font ',9' boxed front\n";
    if (k == 0) gp << "set key at screen " << left + box_w + 0.01 << "," << inset_top << " left top font ',9'\n";
    const auto none = std::vector<std::pair<double, double>>{{w.x0 - 1, w.y0 - 1}};
    gp << "plot '-' with points pt 7 ps 0.9 lc rgb '#1f5fbf' title 'fluid', "
          "'-' with points pt 5 ps 0.8 lc rgb '#404040' title 'wall', "
          "'-' with points pt 5 ps 0.8 lc rgb '#b06000' title 'paddle'\n";
    gp.send1d(d.fluid.empty() ? none : d.fluid);
    gp.send1d(d.fixed.empty() ? none : d.fixed);
    gp.send1d(d.paddle.empty() ? none : d.paddle);
    gp << "unset object 1\nunset label 1\nunset key\n";
  }
  gp << "unset multiplot\nset output\n";
  return facts;
}

}  // namespace io
